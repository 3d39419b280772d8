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

} // namespace
} // namespace hf::render::test
