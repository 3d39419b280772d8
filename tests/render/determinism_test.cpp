// The CPU reference gives the same result every time and for any thread count.
#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {
namespace {

void expect_same(const RenderResult& a, const RenderResult& b) {
    EXPECT_EQ(a.image.width, b.image.width);
    EXPECT_EQ(a.image.height, b.image.height);
    EXPECT_TRUE(a.image.pixels == b.image.pixels);
    ASSERT_EQ(a.strokes.size(), b.strokes.size());
    for (std::size_t k = 0; k < a.strokes.size(); ++k) {
        EXPECT_EQ(a.strokes[k].from, b.strokes[k].from);
        EXPECT_EQ(a.strokes[k].to, b.strokes[k].to);
        EXPECT_EQ(a.strokes[k].grey, b.strokes[k].grey);
    }
    EXPECT_TRUE(a.outlines == b.outlines);
    EXPECT_EQ(a.stats.pixels, b.stats.pixels);
    EXPECT_EQ(a.stats.hits, b.stats.hits);
    EXPECT_EQ(a.stats.mean_steps, b.stats.mean_steps);
    EXPECT_EQ(a.stats.max_steps, b.stats.max_steps);
    EXPECT_EQ(a.stats.field_evaluations, b.stats.field_evaluations);
}

class Determinism : public ::testing::TestWithParam<Style> {};

TEST_P(Determinism, SameOptionsTwiceAndAnyThreadCount) {
    const CompileResult model = compile_model("torus.hf");
    RenderOptions options = options_for(model, GetParam(), 160);
    options.azimuth = 30;
    options.elevation = 20;
    const RenderResult once = render_cpu(model, options, 1);
    EXPECT_GT(once.stats.hits, 1000);
    expect_same(once, render_cpu(model, options, 1));
    expect_same(once, render_cpu(model, options, 4));
}

INSTANTIATE_TEST_SUITE_P(Styles, Determinism,
                         ::testing::Values(Style::Strokes, Style::Random, Style::Dither4),
                         [](const ::testing::TestParamInfo<Style>& param_info) {
                             switch (param_info.param) {
                             case Style::Strokes:
                                 return std::string("strokes");
                             case Style::Random:
                                 return std::string("random");
                             default:
                                 return std::string("dither4");
                             }
                         });

} // namespace
} // namespace hf::render::test
