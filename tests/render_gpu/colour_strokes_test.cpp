// The colour stroke styles (colour-pencil, brush; docs/rendering.md, "Colour styles"):
// - GPU = CPU reference per channel (at most 0.5% of the pixels off by more than 64 in any
//   channel, as colour_test.cpp) on the sphere, chair, ant, tiger and the coloured models of
//   tests/attributes/, with the project's defaults (contour lines, surface anchors) and with the
//   paper's lines on the coloured toy; the strokes the GPU's render lists carry their pencils (and
//   brush shapes) as the CPU's do.
// - A sphere that hfA_SetColor makes red is red in colour-pencil on its lit side (every coloured
//   pixel's hue within 10 degrees), on the GPU and the CPU.
// - The same render twice gives the same bytes; a tiled render gives the whole picture's.
// - The paper grain shows: a pixel whose tooth is 0 is paper white, and among the pixels whose
//   tooth is 1 more than a tenth are inked.
// - --svg draws colour-pencil strokes as coloured lines and brush strokes as filled polygons.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/pencil_colour.hpp"
#include "host/render/renderer.hpp"
#include "host/render/svg.hpp"
#include "host/render/tiled_render.hpp"
#include "tests/render/image_diff.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/colour_compare.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// A model file and the image size it is compared at (the CPU reference interprets the model:
/// the costly ones smaller, as gpu_vs_cpu_test.cpp does).
struct ModelSize {
    const char* path;
    int size;
};

void PrintTo(const ModelSize& model, std::ostream* out) {
    *out << model.path << " at " << model.size << "x" << model.size;
}

const ModelSize k_cases[] = {
    {HFSKETCH_MODELS_DIR "/sphere.hf", 160},
    {HFSKETCH_MODELS_DIR "/chair.hf", 160},
    {HFSKETCH_MODELS_DIR "/ant.hf", 160},
    {HFSKETCH_MODELS_DIR "/tiger.hf", 160},
    {HFSKETCH_ATTRIBUTES_DIR "/coloured_toy.hf", 160},
    {HFSKETCH_ATTRIBUTES_DIR "/attribute_mix.hf", 96},
    {HFSKETCH_ATTRIBUTES_DIR "/callee_copy.hf", 96},
    {HFSKETCH_ATTRIBUTES_DIR "/noise_colours.hf", 96},
};

CompileResult compile_file(const std::string& path) {
    std::string error;
    std::optional<CompileResult> model = compile_model_file(path, error);
    if (!model) {
        throw std::runtime_error(error);
    }
    return std::move(*model);
}

/// The project's defaults (contour lines, form directions, surface anchors) at size x size.
RenderOptions default_options(const CompileResult& model, Style style, int size) {
    RenderOptions options;
    options.style = style;
    options.width = size;
    options.height = size;
    if (model.info.bbox) {
        options.bbox = *model.info.bbox;
    }
    options.params = model.info.params.value_or(std::vector<double>{});
    return options;
}

/// The GPU's render of `options` against the CPU reference's: colour per channel, grey, and
/// the strokes' pencils.
void expect_gpu_matches_cpu(const CompileResult& model, const RenderOptions& options,
                            const std::string& name) {
    std::string error;
    const std::optional<RenderResult> gpu =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(gpu) << error;
    const RenderResult cpu = render_cpu(model, options);
    const std::size_t pixels = static_cast<std::size_t>(options.width) * options.height;
    ASSERT_EQ(gpu->colour.size(), 3 * pixels);
    ASSERT_EQ(cpu.colour.size(), 3 * pixels);
    const long long off = colour_differences(gpu->colour, cpu.colour, k_gpu_cpu_tolerance.channel);
    std::printf("%s %s: %lld of %zu pixels off by more than %d\n", name.c_str(),
                style_name(options.style), off, pixels, k_gpu_cpu_tolerance.channel);
    EXPECT_LE(static_cast<double>(off) / static_cast<double>(pixels),
              k_gpu_cpu_tolerance.max_fraction);
    EXPECT_TRUE(images_match(gpu->image, cpu.image, k_gpu_cpu_tolerance, diff_folder(diff_root())));
    // Every stroke carries its pencil, the brush's its shape too, on both back ends.
    EXPECT_FALSE(cpu.strokes.empty());
    EXPECT_NEAR(static_cast<double>(gpu->strokes.size()), static_cast<double>(cpu.strokes.size()),
                0.02 * static_cast<double>(cpu.strokes.size()) + 2.0);
    for (const RenderResult* result : {&*gpu, &cpu}) {
        for (const StrokeSegment& stroke : result->strokes) {
            ASSERT_TRUE(stroke.pencil.has_value());
            ASSERT_EQ(stroke.brush.has_value(), options.style == Style::Brush);
        }
    }
}

using Case = std::tuple<ModelSize, Style>;

class ColourStrokesMatchCpu : public testing::TestWithParam<Case> {};

TEST_P(ColourStrokesMatchCpu, defaults) {
    const auto& [model_size, style] = GetParam();
    const CompileResult model = compile_file(model_size.path);
    expect_gpu_matches_cpu(model, default_options(model, style, model_size.size), model_size.path);
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
    std::string path = std::get<0>(info.param).path;
    std::string name = path.substr(path.rfind('/') + 1);
    name = name.substr(0, name.find('.'));
    std::string style = style_name(std::get<1>(info.param));
    std::replace(style.begin(), style.end(), '-', '_');
    return name + "_" + style;
}

INSTANTIATE_TEST_SUITE_P(Models, ColourStrokesMatchCpu,
                         testing::Combine(testing::ValuesIn(k_cases),
                                          testing::Values(Style::ColourPencil, Style::Brush)),
                         case_name);

TEST(ColourStrokes, PaperLinesMatchCpu) {
    const CompileResult model = compile_file(HFSKETCH_ATTRIBUTES_DIR "/coloured_toy.hf");
    for (Style style : {Style::ColourPencil, Style::Brush}) {
        expect_gpu_matches_cpu(model, options_for(model, style, 160), "coloured_toy paper");
    }
}

TEST(ColourStrokes, RedSphereIsRedOnItsLitSide) {
    std::string error;
    const std::optional<CompileResult> model =
        compile_source(SourceFile{"red.hf", k_red_ball_source}, error);
    ASSERT_TRUE(model) << error;
    const int size = 160;
    const RenderOptions options = default_options(*model, Style::ColourPencil, size);
    const std::optional<RenderResult> gpu =
        render_model(*model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(gpu) << error;
    const RenderResult cpu = render_cpu(*model, options);
    for (const RenderResult* result : {&*gpu, &cpu}) {
        // The lit side: the main light is up and to the right of the viewer. Coloured pixels:
        // channels at least 40 apart (paler ones round to noisy hues).
        int coloured = 0;
        double worst = 0.0;
        for (int y = 0; y < size / 2; ++y) {
            for (int x = size / 2; x < size; ++x) {
                const std::size_t k = static_cast<std::size_t>(y) * size + x;
                const std::uint8_t* rgb = result->colour.data() + 3 * k;
                const auto [lo, hi] = std::minmax({rgb[0], rgb[1], rgb[2]});
                if (result->hit_mask[k] != 0 && hi - lo >= 40) {
                    ++coloured;
                    worst = std::max(worst, std::abs(hue_of(rgb)));
                }
            }
        }
        std::printf("%s: %d coloured pixels on the lit quarter, worst hue %.2f degrees\n",
                    result == &cpu ? "CPU" : "GPU", coloured, worst);
        EXPECT_GT(coloured, 200);
        EXPECT_LE(worst, 10.0) << (result == &cpu ? "CPU" : "GPU");
    }
}

TEST(ColourStrokes, SameBytesTwiceAndTilesGiveTheWhole) {
    const CompileResult model = compile_file(HFSKETCH_ATTRIBUTES_DIR "/coloured_toy.hf");
    for (Style style : {Style::ColourPencil, Style::Brush}) {
        RenderOptions options = default_options(model, style, 203);
        options.height = 157;
        std::string error;
        const std::optional<RenderResult> first =
            render_model(model, options, Backend::Gpu, GlApi::Egl, error);
        ASSERT_TRUE(first) << error;
        const std::optional<RenderResult> second =
            render_model(model, options, Backend::Gpu, GlApi::Egl, error);
        ASSERT_TRUE(second) << error;
        EXPECT_EQ(first->colour, second->colour) << style_name(style);
        EXPECT_EQ(render_svg(*first), render_svg(*second)) << style_name(style);
        for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
            const std::optional<RenderResult> whole =
                backend == Backend::Gpu ? first
                                        : std::optional<RenderResult>(render_cpu(model, options));
            std::vector<std::uint8_t> tiled;
            TiledOutput output;
            output.keep_svg_parts = true;
            output.rows = [&tiled](std::span<const std::uint8_t> rows, std::string&) {
                tiled.insert(tiled.end(), rows.begin(), rows.end());
                return true;
            };
            const std::optional<TiledResult> result =
                render_tiled(model, options, backend, GlApi::Egl, 37, output, error);
            ASSERT_TRUE(result) << error;
            EXPECT_EQ(tiled, whole->colour) << style_name(style);
            EXPECT_EQ(render_svg(result->width, result->height, result->strokes, result->line_ink,
                                 result->picture),
                      render_svg(*whole))
                << style_name(style);
        }
    }
}

TEST(ColourStrokes, PencilSkipsTheGrain) {
    const CompileResult model = compile_file(HFSKETCH_MODELS_DIR "/sphere.hf");
    const int size = 160;
    const RenderOptions options = default_options(model, Style::ColourPencil, size);
    std::string error;
    const std::optional<RenderResult> gpu =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(gpu) << error;
    const RenderResult cpu = render_cpu(model, options);
    for (const RenderResult* result : {&*gpu, &cpu}) {
        long long skipped = 0;
        long long skipped_inked = 0;
        long long full = 0;
        long long full_inked = 0;
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const std::size_t k = static_cast<std::size_t>(y) * size + x;
                if (result->hit_mask[k] == 0 || result->line_ink[k] != 0) {
                    continue;
                }
                const std::uint8_t* rgb = result->colour.data() + 3 * k;
                const bool inked = std::min({rgb[0], rgb[1], rgb[2]}) < 250;
                const double tooth = paper_tooth(glm::ivec2(x, y), options.seed);
                if (tooth == 0.0) {
                    ++skipped;
                    skipped_inked += inked ? 1 : 0;
                } else if (tooth == 1.0) {
                    ++full;
                    full_inked += inked ? 1 : 0;
                }
            }
        }
        std::printf("%s: tooth 0: %lld pixels, %lld inked; tooth 1: %lld pixels, %lld inked\n",
                    result == &cpu ? "CPU" : "GPU", skipped, skipped_inked, full, full_inked);
        EXPECT_GT(skipped, 500);
        EXPECT_EQ(skipped_inked, 0);
        // The strokes cover about a sixth of the sphere's pixels where the paper takes them.
        EXPECT_GT(static_cast<double>(full_inked), 0.1 * static_cast<double>(full));
    }
}

TEST(ColourStrokes, SvgStrokesCarryTheirColours) {
    const CompileResult model = compile_file(HFSKETCH_ATTRIBUTES_DIR "/coloured_toy.hf");
    std::string error;
    const std::optional<RenderResult> pencil = render_model(
        model, default_options(model, Style::ColourPencil, 96), Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(pencil) << error;
    const std::string pencil_svg = render_svg(*pencil);
    EXPECT_EQ(pencil_svg.find("<polygon"), std::string::npos);
    // The toy's red ball, green ring and blue-to-yellow block: strokes of unequal channels.
    int coloured = 0;
    for (std::size_t line = pencil_svg.find("<line "); line != std::string::npos;
         line = pencil_svg.find("<line ", line + 1)) {
        const std::size_t at = pencil_svg.find("stroke=\"rgb(", line);
        ASSERT_NE(at, std::string::npos);
        int r = 0;
        int g = 0;
        int b = 0;
        ASSERT_EQ(std::sscanf(pencil_svg.c_str() + at, "stroke=\"rgb(%d,%d,%d)", &r, &g, &b), 3);
        coloured += (r != g || g != b) ? 1 : 0;
    }
    EXPECT_GT(coloured, 20);
    EXPECT_EQ(static_cast<std::size_t>(coloured), pencil->strokes.size());

    const std::optional<RenderResult> brush = render_model(
        model, default_options(model, Style::Brush, 96), Backend::Gpu, GlApi::Egl, error);
    ASSERT_TRUE(brush) << error;
    const std::string brush_svg = render_svg(*brush);
    std::size_t polygons = 0;
    for (std::size_t at = brush_svg.find("<polygon"); at != std::string::npos;
         at = brush_svg.find("<polygon", at + 1)) {
        ++polygons;
    }
    EXPECT_EQ(polygons, brush->strokes.size());
    EXPECT_GT(polygons, 20u);
    EXPECT_EQ(brush_svg.find("<line"), std::string::npos);
}

} // namespace
} // namespace hf::render::test
