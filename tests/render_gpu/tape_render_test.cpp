// The GPU renderer on the tape interpreter (GpuRenderer::create_from_tape) draws the picture the
// model's own GLSL draws: models/sphere.hf against its tape, hfSphere(x, 0,0,0, 5) lowered.

#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "host/context/egl_context.hpp"
#include "host/render/gpu_renderer.hpp"
#include "tests/render/image_diff.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"
#include "tests/tape_builder.hpp"

namespace hf::render::test {
namespace {

TEST(TapeRender, sphere_tape_draws_the_glsl_picture) {
    std::string error;
    std::optional<CompileResult> model = compile_project_model("sphere", error);
    ASSERT_TRUE(model) << error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    ASSERT_NE(context, nullptr) << error;
    hf::test::TapeBuilder b;
    const tape::Tape sphere = b.finish(b.sphere(0.0, 0.0, 0.0, 5.0));
    std::optional<GpuRenderer> glsl = GpuRenderer::create(context->gl(), *model, error);
    ASSERT_TRUE(glsl) << error;
    std::optional<GpuRenderer> taped =
        GpuRenderer::create_from_tape(context->gl(), *model, sphere, error);
    ASSERT_TRUE(taped) << error;
    for (const Style style : {Style::Shaded, Style::Dither4, Style::Strokes}) {
        const RenderOptions options = options_for(*model, style, 96);
        const std::optional<RenderResult> want = glsl->render(options, error);
        ASSERT_TRUE(want) << error;
        const std::optional<RenderResult> got = taped->render(options, error);
        ASSERT_TRUE(got) << error;
        EXPECT_EQ(got->stats.cut_short, 0) << style_name(style);
        EXPECT_EQ(got->hit_mask, want->hit_mask) << style_name(style);
        // The tape's sphere is (x - 0)^2 + ... where the GLSL's is dot(d, d): float roundings
        // apart: 15 of 9216 shaded pixels are a grey level off.
        EXPECT_TRUE(images_match(got->image, want->image, {1, 0.0},
                                 diff_folder(diff_root()) + "_" + style_name(style)));
    }
}

// hfsketch render --eval tape (GpuRenderer::create_for): models lowered with their parameters,
// drawn with per-tile tapes, against their GLSL: the same hits, and pictures a grey level apart
// at most (the tape's float constants round once where the GLSL computes them). The chair and
// the CSG model (unions and intersections, so their tiles' tapes are shorter than the whole),
// loops.hf (loops and a point-dependent if) and sample.hf (blends and hfSuperell).
class TapeModels : public testing::TestWithParam<const char*> {};

TEST_P(TapeModels, eval_tape_draws_the_glsl_picture) {
    std::string error;
    std::optional<CompileResult> model = compile_project_model(GetParam(), error);
    ASSERT_TRUE(model) << error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    ASSERT_NE(context, nullptr) << error;
    RenderOptions options = options_for(*model, Style::Strokes, 96);
    std::optional<GpuRenderer> glsl =
        GpuRenderer::create_for(context->gl(), *model, options, error);
    ASSERT_TRUE(glsl) << error;
    EXPECT_EQ(glsl->evaluation(), Evaluation::Glsl);
    options.evaluation = Evaluation::Tape;
    std::optional<GpuRenderer> taped =
        GpuRenderer::create_for(context->gl(), *model, options, error);
    ASSERT_TRUE(taped) << error;
    EXPECT_EQ(taped->evaluation(), Evaluation::Tape);
    const std::optional<RenderResult> want = glsl->render(options, error);
    ASSERT_TRUE(want) << error;
    const std::optional<RenderResult> got = taped->render(options, error);
    ASSERT_TRUE(got) << error;
    EXPECT_EQ(got->stats.evaluation, "tape");
    EXPECT_GT(got->stats.tape_instructions, 0);
    EXPECT_EQ(got->stats.cut_short, 0);
    EXPECT_EQ(got->hit_mask, want->hit_mask);
    EXPECT_TRUE(images_match(got->image, want->image, {1, 0.002},
                             diff_folder(diff_root()) + "_" + GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Models, TapeModels, testing::Values("chair", "loops", "sample", "cube"),
                         [](const testing::TestParamInfo<const char*>& param) {
                             return std::string(param.param);
                         });

// A model the tape cannot express is refused with the lowering's reason.
TEST(TapeRender, a_model_without_a_tape_is_refused) {
    std::string error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    ASSERT_NE(context, nullptr) << error;
    const std::optional<CompileResult> endless = compile_source(
        SourceFile{"endless.hf",
                   "m(x[3], a[1]) {\n  t = x[1];\n  while t < 2 loop\n    t = t + 1;\n  endloop;\n"
                   "  m = t - 3;\n}\n"},
        error);
    ASSERT_TRUE(endless) << error;
    RenderOptions options = options_for(*endless, Style::Strokes, 32);
    options.evaluation = Evaluation::Tape;
    EXPECT_FALSE(GpuRenderer::create_for(context->gl(), *endless, options, error));
    EXPECT_EQ(error, "the model cannot be evaluated as a tape: a while loop whose condition "
                     "depends on the point (line 3)");
}

// The interpreter is compiled with the op groups of the first lowering; parameters whose tape
// needs another group are refused, not drawn with that group's values left 0.
TEST(TapeRefusal, parameters_that_need_operations_the_interpreter_lacks) {
    std::string error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    ASSERT_NE(context, nullptr) << error;
    const std::optional<CompileResult> model = compile_source(
        SourceFile{"switch.hf",
                   "m(x[3], a[1]) {\n  v = 1 - x[1] * x[1] - x[2] * x[2] - x[3] * x[3];\n"
                   "  if a[1] > 0 then\n    v = sin(x[1]) - x[2];\n  endif;\n"
                   "  m = v;\n}\n"},
        error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, Style::Shaded, 16);
    options.bbox = Bbox{{-2, -2, -2}, {2, 2, 2}};
    options.evaluation = Evaluation::Tape;
    options.params = {0.0};
    std::optional<GpuRenderer> renderer =
        GpuRenderer::create_for(context->gl(), *model, options, error);
    ASSERT_TRUE(renderer) << error;
    const std::optional<RenderResult> ball = renderer->render(options, error);
    ASSERT_TRUE(ball) << error;
    EXPECT_GT(ball->stats.hits, 0);
    options.params = {1.0};
    EXPECT_FALSE(renderer->render(options, error));
    EXPECT_NE(error.find("needs operations that the tape interpreter was not built with"),
              std::string::npos)
        << error;
    options.params = {0.0};
    const std::optional<RenderResult> again = renderer->render(options, error);
    ASSERT_TRUE(again) << error;
    EXPECT_EQ(again->hit_mask, ball->hit_mask);
}

} // namespace
} // namespace hf::render::test
