// Block centres that llvmpipe's loop limit cuts short go on in resumed draws of the mega-pixel
// pass (issue 14; docs/rendering.md, "Rays cut short"). Before, such a block had no centre: no
// strokes or dither where the CPU reference has them: on bezier.hf (whose intervals give up
// near the surface, so that its rays make hundreds of point evaluations, each a loop over the
// 75 control values of hfBezierVolume)
// at 200x200 with the paper's lines and strokes, 1.92% of the pixels of the strokes and 0.52%
// of dither8 differed from the CPU reference by more than 64 (the tolerance is 0.5%); now
// 0.01% and 0.00%. The GPU must match the CPU reference after more than one draw of the
// mega-pixel pass.

#include <gtest/gtest.h>

#include "tests/render_gpu/gpu_cpu_match.hpp"

namespace hf::render::test {
namespace {

constexpr int k_size = 200;

class ResumedBlocks : public testing::TestWithParam<Style> {};

TEST_P(ResumedBlocks, BezierMatchesCpu) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("bezier", error);
    ASSERT_TRUE(model) << error;
    const RenderOptions options = options_for(*model, GetParam(), k_size);
    RenderStats stats;
    expect_gpu_matches_cpu(*model, options, GlApi::Egl, &stats);
    EXPECT_GT(stats.megapixel_draws, 1) << "no block centre was cut short: the test tests nothing";
    EXPECT_EQ(stats.cut_short, 0);
}

INSTANTIATE_TEST_SUITE_P(Styles, ResumedBlocks, testing::Values(Style::Dither8, Style::Strokes),
                         [](const testing::TestParamInfo<Style>& param) {
                             return std::string(style_name(param.param));
                         });

} // namespace
} // namespace hf::render::test
