// Colour output (host/render/colour.hpp, glsl/render/colour.frag): a model whose object has s is
// drawn in the colour of its surfaces.
// - The GPU's colour picture matches the CPU reference's in every style, within the regression
//   tests' tolerance per channel (at most 0.5% of the pixels off by more than 64 in any
//   channel), and its grey picture as every model's does.
// - A sphere that hfA_SetColor makes red is red on its lit side (hue within 10 degrees), on the
//   GPU and the CPU.
// - A tiled render gives the same colours as a whole one.
// - A model without s has no colour picture.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/colour.hpp"
#include "host/render/renderer.hpp"
#include "host/render/svg.hpp"
#include "host/render/tiled_render.hpp"
#include "tests/render/image_diff.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/colour_compare.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

constexpr int k_size = 160;

CompileResult compile_with_glsl(const std::string& path) {
    std::string error;
    const std::optional<SourceFile> source = read_source_file(path, error);
    if (!source) {
        throw std::runtime_error(error);
    }
    CompileResult result = compile(*source, CompileOptions{});
    if (!result.ok) {
        throw std::runtime_error(path + " does not compile");
    }
    return result;
}

CompileResult compile_text_with_glsl(const std::string& text) {
    CompileResult result = compile(SourceFile{"colour.hf", text}, CompileOptions{});
    if (!result.ok) {
        throw std::runtime_error("the test model does not compile");
    }
    return result;
}

CompileResult coloured_toy() {
    return compile_with_glsl(std::string(HFSKETCH_ATTRIBUTES_DIR) + "/coloured_toy.hf");
}

class ColourMatchesCpu : public testing::TestWithParam<Style> {};

TEST_P(ColourMatchesCpu, coloured_toy) {
    const CompileResult model = coloured_toy();
    const RenderOptions options = options_for(model, GetParam(), k_size);
    std::string error;
    const std::optional<RenderResult> gpu =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(gpu) << error;
    const RenderResult cpu = render_cpu(model, options);
    const std::size_t bytes = 3 * static_cast<std::size_t>(k_size) * k_size;
    ASSERT_EQ(gpu->colour.size(), bytes);
    ASSERT_EQ(cpu.colour.size(), bytes);
    const long long off = colour_differences(gpu->colour, cpu.colour, k_gpu_cpu_tolerance.channel);
    std::printf("%s: %lld of %d pixels off by more than %d\n", style_name(GetParam()), off,
                k_size * k_size, k_gpu_cpu_tolerance.channel);
    EXPECT_LE(static_cast<double>(off) / (k_size * k_size), k_gpu_cpu_tolerance.max_fraction);
    EXPECT_TRUE(images_match(gpu->image, cpu.image, k_gpu_cpu_tolerance, diff_folder(diff_root())));
    // Colour where the surface is: some pixel is far from grey.
    long long coloured = 0;
    for (std::size_t k = 0; k < bytes; k += 3) {
        const auto [lo, hi] = std::minmax({cpu.colour[k], cpu.colour[k + 1], cpu.colour[k + 2]});
        coloured += hi - lo > 64 ? 1 : 0;
    }
    EXPECT_GE(coloured, 50);
}

INSTANTIATE_TEST_SUITE_P(Styles, ColourMatchesCpu,
                         testing::Values(Style::Shaded, Style::Silhouette, Style::Dither8,
                                         Style::Dither4, Style::Random, Style::Strokes),
                         [](const testing::TestParamInfo<Style>& param) {
                             return style_name(param.param);
                         });

TEST(Colour, RedSphereIsRedOnItsLitSide) {
    const CompileResult model = compile_text_with_glsl(k_red_ball_source);
    const RenderOptions options = options_for(model, Style::Shaded, k_size);
    std::string error;
    const std::optional<RenderResult> gpu =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(gpu) << error;
    const RenderResult cpu = render_cpu(model, options);
    for (const RenderResult* result : {&*gpu, &cpu}) {
        int lit = 0;
        double worst = 0.0;
        for (std::size_t k = 0; k < result->hit_mask.size(); ++k) {
            const std::uint8_t* rgb = result->colour.data() + 3 * k;
            if (result->hit_mask[k] != 0 && result->image.pixels[k] > 128) {
                ++lit;
                worst = std::max(worst, std::abs(hue_of(rgb)));
            }
        }
        EXPECT_GT(lit, 1000);
        EXPECT_LE(worst, 10.0) << (result == &cpu ? "CPU" : "GPU");
    }
}

TEST(Colour, TilesGiveTheWholePicturesColours) {
    const CompileResult model = coloured_toy();
    RenderOptions options = options_for(model, Style::Strokes, 203);
    options.height = 157;
    std::string error;
    const std::optional<RenderResult> whole =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(whole) << error;
    std::vector<std::uint8_t> tiled;
    TiledOutput output;
    output.rows = [&tiled](std::span<const std::uint8_t> rows, std::string&) {
        tiled.insert(tiled.end(), rows.begin(), rows.end());
        return true;
    };
    ASSERT_TRUE(render_tiled(model, options, Backend::Gpu, GlApi::Egl, 37, output, error)) << error;
    EXPECT_EQ(tiled, whole->colour);
}

// The strokes style's strokes of a model with s carry the colour their ink is drawn in, so the
// SVG's lines are the PNG's colours: every stroke of the red sphere has a pencil, at least 95%
// of them the ink of its red, on the GPU and the CPU, and its pen paths are drawn in the colour
// of the PNG's line pixels under them (red); a model without s keeps grey strokes and black
// paths.
TEST(Colour, SvgStrokesAndLinesOfAModelWithSAreInItsColours) {
    const CompileResult model = compile_text_with_glsl(k_red_ball_source);
    const RenderOptions options = options_for(model, Style::Strokes, k_size);
    std::string error;
    const std::optional<RenderResult> gpu =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(gpu) << error;
    const RenderResult cpu = render_cpu(model, options);
    for (const RenderResult* result : {&*gpu, &cpu}) {
        SCOPED_TRACE(result == &cpu ? "CPU" : "GPU");
        ASSERT_GT(result->strokes.size(), 100u);
        std::size_t red = 0;
        for (const StrokeSegment& stroke : result->strokes) {
            ASSERT_TRUE(stroke.pencil.has_value());
            // The ink of the sphere's red, k_ink_shade (0.9, 0.05, 0.1); a stroke whose middle
            // and block centre miss the sphere takes --colour's.
            red += glm::distance(*stroke.pencil, k_ink_shade * glm::dvec3(0.9, 0.05, 0.1)) < 1e-6;
        }
        EXPECT_GE(static_cast<double>(red), 0.95 * static_cast<double>(result->strokes.size()));
        const std::string svg = render_svg(*result);
        int paths = 0;
        for (std::size_t at = svg.find("<polyline stroke=\"rgb("); at != std::string::npos;
             at = svg.find("<polyline stroke=\"rgb(", at + 1)) {
            int r = 0;
            int g = 0;
            int b = 0;
            ASSERT_EQ(std::sscanf(svg.c_str() + at, "<polyline stroke=\"rgb(%d,%d,%d)", &r, &g, &b),
                      3);
            EXPECT_GT(r, g + 40);
            EXPECT_GT(r, b + 40);
            ++paths;
        }
        EXPECT_GE(paths, 1);
        EXPECT_EQ(svg.find("<polyline stroke-width"), std::string::npos);
    }
    const CompileResult grey = compile_with_glsl(std::string(HFSKETCH_MODELS_DIR) + "/sphere.hf");
    const std::optional<RenderResult> plain =
        render_model(grey, options_for(grey, Style::Strokes, 64), Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(plain) << error;
    ASSERT_FALSE(plain->strokes.empty());
    for (const StrokeSegment& stroke : plain->strokes) {
        EXPECT_FALSE(stroke.pencil.has_value());
    }
    EXPECT_EQ(render_svg(*plain).find("<polyline stroke=\""), std::string::npos);
}

TEST(Colour, AModelWithoutSHasNoColourPicture) {
    const CompileResult model = compile_with_glsl(std::string(HFSKETCH_MODELS_DIR) + "/sphere.hf");
    std::string error;
    const std::optional<RenderResult> gpu = render_model(
        model, options_for(model, Style::Strokes, 64), Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(gpu) << error;
    EXPECT_TRUE(gpu->colour.empty());
    EXPECT_TRUE(render_cpu(model, options_for(model, Style::Strokes, 64)).colour.empty());
    EXPECT_EQ(colour_channels(model, Style::Strokes), 1);
    EXPECT_EQ(colour_channels(model, Style::Watercolour), 3);
}

} // namespace
} // namespace hf::render::test
