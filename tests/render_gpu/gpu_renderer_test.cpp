// The GPU renderer as a component: GL objects reused between frames, the stroke list for SVG
// against what the shader drew, the counters, and how it fails (sizes, shaders that do not
// build). Runs on EGL (llvmpipe where there is no GPU).

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "host/context/egl_context.hpp"
#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/cpu_reference/styles.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/render/renderer.hpp"
#include "host/render/stroke_rules.hpp"
#include "tests/render/image_diff.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// A current EGL context and a GpuRenderer of one model on it (destroyed in that order).
struct GpuFixture {
    std::unique_ptr<host::GlContext> context;
    std::optional<GpuRenderer> renderer;
    CompileResult model;
};

/// Makes the fixture for models/<name>.hf; fails the test when anything is missing.
void make_fixture(const std::string& name, GpuFixture& fixture) {
    std::string error;
    std::optional<CompileResult> model = compile_project_model(name, error);
    ASSERT_TRUE(model) << error;
    fixture.model = std::move(*model);
    fixture.context = host::create_egl_surfaceless_context(error);
    ASSERT_NE(fixture.context, nullptr) << error;
    fixture.renderer = GpuRenderer::create(fixture.context->gl(), fixture.model, error);
    ASSERT_TRUE(fixture.renderer) << error;
}

RenderResult render_or_fail(GpuRenderer& renderer, const RenderOptions& options) {
    std::string error;
    std::optional<RenderResult> result = renderer.render(options, error);
    EXPECT_TRUE(result) << error;
    return result ? std::move(*result) : RenderResult{};
}

TEST(GpuRenderer, frames_reuse_the_renderer_and_match_fresh_ones) {
    GpuFixture fixture;
    ASSERT_NO_FATAL_FAILURE(make_fixture("sphere", fixture));
    EXPECT_EQ(fixture.renderer->image_texture(), 0u);
    const RenderOptions strokes = options_for(fixture.model, Style::Strokes, 64);
    RenderOptions dither = options_for(fixture.model, Style::Dither4, 50);
    dither.height = 30;

    const RenderResult first = render_or_fail(*fixture.renderer, strokes);
    EXPECT_NE(fixture.renderer->image_texture(), 0u);
    const RenderResult resized = render_or_fail(*fixture.renderer, dither);
    const RenderResult again = render_or_fail(*fixture.renderer, strokes);
    EXPECT_EQ(resized.image.width, 50);
    EXPECT_EQ(resized.image.height, 30);
    EXPECT_EQ(first.image.pixels, again.image.pixels);

    std::string error;
    std::optional<GpuRenderer> fresh =
        GpuRenderer::create(fixture.context->gl(), fixture.model, error);
    ASSERT_TRUE(fresh) << error;
    EXPECT_EQ(render_or_fail(*fresh, dither).image.pixels, resized.image.pixels);
}

TEST(GpuRenderer, stroke_list_is_what_the_shader_drew) {
    GpuFixture fixture;
    ASSERT_NO_FATAL_FAILURE(make_fixture("sphere", fixture));
    const RenderOptions options = options_for(fixture.model, Style::Strokes, 160);
    const RenderResult gpu = render_or_fail(*fixture.renderer, options);
    ASSERT_GT(gpu.strokes.size(), 100u);

    // The pixel classes, from two more frames: silhouette pixels are black in style silhouette;
    // lit from behind with no sub light every visible surface has E < 0.998, so in style
    // shaded exactly the background is white.
    RenderOptions silhouette = options;
    silhouette.style = Style::Silhouette;
    const GreyImage silhouettes = render_or_fail(*fixture.renderer, silhouette).image;
    RenderOptions back_lit = options;
    back_lit.style = Style::Shaded;
    back_lit.light = {0, 0, -1000};
    back_lit.sub_light.reset();
    const GreyImage shaded = render_or_fail(*fixture.renderer, back_lit).image;

    // Ink the list on the host as the CPU reference inks, and compare with the shader's picture.
    GreyImage expected = gpu.image;
    for (int j = 0; j < expected.height; ++j) {
        for (int i = 0; i < expected.width; ++i) {
            std::uint8_t grey = k_white;
            if (silhouettes.at(i, j) == k_black) {
                grey = k_black;
            } else if (shaded.at(i, j) != k_white) {
                double ink = 1.0;
                const glm::dvec2 q(i + 0.5, j + 0.5);
                for (const StrokeSegment& stroke : gpu.strokes) {
                    if (segment_distance(q, stroke.from, stroke.to) < k_stroke_half_width) {
                        ink = std::min(ink, stroke.grey);
                    }
                }
                grey = grey_byte(ink);
            }
            expected.pixels[static_cast<std::size_t>(j * expected.width + i)] = grey;
        }
    }
    // Pixel centres within float rounding of a stroke's edge may go either way.
    EXPECT_TRUE(
        images_match(gpu.image, expected, ImageTolerance{1, 0.002}, diff_folder(diff_root())));
}

TEST(GpuRenderer, stroke_list_matches_the_cpu_reference) {
    GpuFixture fixture;
    ASSERT_NO_FATAL_FAILURE(make_fixture("sphere", fixture));
    const RenderOptions options = options_for(fixture.model, Style::Strokes, 200);
    const RenderResult gpu = render_or_fail(*fixture.renderer, options);
    const RenderResult cpu = render_cpu(fixture.model, options);
    ASSERT_EQ(gpu.strokes.size(), cpu.strokes.size());
    for (std::size_t k = 0; k < gpu.strokes.size(); ++k) {
        EXPECT_NEAR(gpu.strokes[k].from.x, cpu.strokes[k].from.x, 1e-3) << "stroke " << k;
        EXPECT_NEAR(gpu.strokes[k].from.y, cpu.strokes[k].from.y, 1e-3) << "stroke " << k;
        EXPECT_NEAR(gpu.strokes[k].to.x, cpu.strokes[k].to.x, 1e-3) << "stroke " << k;
        EXPECT_NEAR(gpu.strokes[k].to.y, cpu.strokes[k].to.y, 1e-3) << "stroke " << k;
        EXPECT_NEAR(gpu.strokes[k].grey, cpu.strokes[k].grey, 1e-4) << "stroke " << k;
    }
    EXPECT_EQ(gpu.outlines, cpu.outlines);
}

TEST(GpuRenderer, counters_agree_with_the_cpu_reference) {
    GpuFixture fixture;
    ASSERT_NO_FATAL_FAILURE(make_fixture("sphere", fixture));
    const RenderOptions options = options_for(fixture.model, Style::Dither8, 120);
    const RenderResult gpu = render_or_fail(*fixture.renderer, options);
    const RenderResult cpu = render_cpu(fixture.model, options);
    EXPECT_EQ(gpu.stats.pixels, 120 * 120);
    EXPECT_NEAR(static_cast<double>(gpu.stats.hits), static_cast<double>(cpu.stats.hits),
                0.001 * static_cast<double>(cpu.stats.hits));
    EXPECT_NEAR(gpu.stats.mean_steps, cpu.stats.mean_steps, 0.01 * cpu.stats.mean_steps);
    EXPECT_NEAR(static_cast<double>(gpu.stats.field_evaluations),
                static_cast<double>(cpu.stats.field_evaluations),
                0.01 * static_cast<double>(cpu.stats.field_evaluations));
    EXPECT_GT(gpu.stats.max_steps, 0);
    std::vector<std::string> passes;
    for (const auto& [name, ms] : gpu.stats.pass_ms) {
        passes.push_back(name);
        EXPECT_GE(ms, 0.0) << name;
    }
    EXPECT_EQ(passes, (std::vector<std::string>{"tiles", "megapixels", "pixels", "composite",
                                                "readback", "outlines"}));
}

TEST(GpuRenderer, refuses_sizes_out_of_range) {
    GpuFixture fixture;
    ASSERT_NO_FATAL_FAILURE(make_fixture("sphere", fixture));
    EXPECT_GT(fixture.renderer->max_image_size(), 0);
    EXPECT_LE(fixture.renderer->max_image_size(), k_max_image_size);
    RenderOptions options = options_for(fixture.model, Style::Shaded, 0);
    options.height = 10;
    std::string error;
    EXPECT_FALSE(fixture.renderer->render(options, error));
    EXPECT_EQ(error, "the image size 0x10 is too small: width and height must be at least 1");
    options.width = 100000;
    options.height = 100000;
    EXPECT_FALSE(fixture.renderer->render(options, error));
    EXPECT_EQ(error, "the image size 100000x100000 is too large: at most 16384 pixels per side");
    EXPECT_FALSE(render_model(fixture.model, options, Backend::Cpu, GlApi::Egl, error));
    EXPECT_EQ(error, "the image size 100000x100000 is too large: at most 16384 pixels per side");
}

TEST(GpuRenderer, reports_a_shader_that_does_not_build) {
    std::string error;
    std::optional<CompileResult> model = compile_project_model("sphere", error);
    ASSERT_TRUE(model) << error;
    model->glsl = "float hf_model(vec3 p) { return p.x }\n";
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    ASSERT_NE(context, nullptr) << error;
    EXPECT_FALSE(GpuRenderer::create(context->gl(), *model, error));
    EXPECT_NE(error.find("the ray tracing shaders did not build: fragment shader did not compile"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("source strings: 0 the model, 1 render/hash.glsl"), std::string::npos)
        << error;
}

TEST(GpuRenderer, maps_the_drivers_errors_back_to_the_model) {
    // glslang accepted the generated GLSL; a line changed afterwards gets a real complaint from
    // the driver (Mesa here), which must come back at the model statement that made the line.
    const std::string text = "-- bbox: 3\n"
                             "m(x[3], a[1]) {\n"
                             "  r = 2;\n"
                             "  m = r * r - x[1] * x[1];\n"
                             "}\n";
    CompileResult model = compile(SourceFile{"rejected.hf", text}, CompileOptions{});
    ASSERT_TRUE(model.ok);
    const std::string line = "v_r = 2.0;";
    const std::size_t at = model.glsl.find(line);
    ASSERT_NE(at, std::string::npos) << model.glsl;
    model.glsl.replace(at, line.size(), "v_r = hf_no_such_function(2.0);");
    std::string error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    ASSERT_NE(context, nullptr) << error;
    EXPECT_FALSE(GpuRenderer::create(context->gl(), model, error));
    const std::string expected_start =
        "the GL driver rejected the GLSL made from the model:\n"
        "rejected.hf:3:3: error: the GL driver rejected the GLSL made from here: ";
    EXPECT_EQ(error.substr(0, expected_start.size()), expected_start) << error;
    EXPECT_NE(error.find("hf_no_such_function"), std::string::npos) << error;
    EXPECT_NE(error.find("\n    r = 2;\n    ^\nthe ray tracing shaders did not build: fragment "
                         "shader did not compile:\n"),
              std::string::npos)
        << error;
}

} // namespace
} // namespace hf::render::test
