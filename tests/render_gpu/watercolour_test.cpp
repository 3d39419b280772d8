// `--style watercolour` (host/render/watercolour.hpp, glsl/render/watercolour.glsl):
// - GPU = CPU reference on the project's models and the coloured models of tests/attributes/
//   (at most 0.5% of the pixels off by more than 64 in any channel);
// - a sphere that hfA_SetColor makes red is red on its lit side (hue within 10 degrees);
// - wet edges: on a box face-on, lit along the view, the pigment is denser near the wash's
//   boundary than inside it;
// - granulation: the wash's density varies from pixel to pixel (the std of a pixel's density
//   minus its 3x3 mean), and that variation is attached to the surface: panned by whole pixels,
//   the pattern moves with the object;
// - deterministic: the same render twice gives the same bytes, and tiles give the whole (and
//   keep the whole picture for --svg).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/camera.hpp"
#include "host/render/renderer.hpp"
#include "host/render/tiled_render.hpp"
#include "host/render/watercolour.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/colour_compare.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

constexpr int k_size = 160;

CompileResult must_compile(const std::optional<CompileResult>& model, const std::string& error) {
    if (!model) {
        throw std::runtime_error(error);
    }
    return *model;
}

CompileResult project_model(const std::string& name) {
    std::string error;
    return must_compile(compile_project_model(name, error), error);
}

CompileResult attributes_model(const std::string& name) {
    std::string error;
    return must_compile(
        compile_model_file(std::string(HFSKETCH_ATTRIBUTES_DIR) + "/" + name + ".hf", error),
        error);
}

CompileResult text_model(const std::string& text) {
    std::string error;
    return must_compile(compile_source(SourceFile{"watercolour.hf", text}, error), error);
}

RenderResult gpu_render(const CompileResult& model, const RenderOptions& options) {
    std::string error;
    std::optional<RenderResult> result =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    if (!result) {
        throw std::runtime_error(error);
    }
    return std::move(*result);
}

struct ModelCase {
    const char* name;
    bool attributes; ///< in tests/attributes/, else models/
};

class WatercolourMatchesCpu : public testing::TestWithParam<ModelCase> {};

TEST_P(WatercolourMatchesCpu, at160) {
    const ModelCase model_case = GetParam();
    const CompileResult model =
        model_case.attributes ? attributes_model(model_case.name) : project_model(model_case.name);
    const RenderOptions options = options_for(model, Style::Watercolour, k_size);
    const RenderResult gpu = gpu_render(model, options);
    const RenderResult cpu = render_cpu(model, options);
    const std::size_t bytes = 3 * static_cast<std::size_t>(k_size) * k_size;
    ASSERT_EQ(gpu.colour.size(), bytes);
    ASSERT_EQ(cpu.colour.size(), bytes);
    const long long off = colour_differences(gpu.colour, cpu.colour, k_gpu_cpu_tolerance.channel);
    const long long near = colour_differences(gpu.colour, cpu.colour, 8);
    std::printf("%s: %lld of %d pixels off by more than %d (%lld by more than 8)\n",
                model_case.name, off, k_size * k_size, k_gpu_cpu_tolerance.channel, near);
    EXPECT_LE(static_cast<double>(off) / (k_size * k_size), k_gpu_cpu_tolerance.max_fraction);
    // The wash is in colour: some pixels far from grey.
    long long coloured = 0;
    for (std::size_t k = 0; k < bytes; k += 3) {
        const auto [lo, hi] = std::minmax({cpu.colour[k], cpu.colour[k + 1], cpu.colour[k + 2]});
        coloured += hi - lo > 64 ? 1 : 0;
    }
    EXPECT_GE(coloured, 50);
}

INSTANTIATE_TEST_SUITE_P(
    Models, WatercolourMatchesCpu,
    testing::Values(ModelCase{"sphere", false}, ModelCase{"chair", false}, ModelCase{"ant", false},
                    ModelCase{"tiger", false}, ModelCase{"coloured_toy", true},
                    ModelCase{"noise_colours", true}, ModelCase{"attribute_mix", true},
                    ModelCase{"callee_copy", true}),
    [](const testing::TestParamInfo<ModelCase>& param) { return std::string(param.param.name); });

TEST(Watercolour, RedSphereIsRedOnItsLitSide) {
    const CompileResult model =
        text_model(k_red_ball_source);
    const RenderOptions options = options_for(model, Style::Watercolour, k_size);
    const RenderResult gpu = gpu_render(model, options);
    const RenderResult cpu = render_cpu(model, options);
    for (const RenderResult* result : {&gpu, &cpu}) {
        // The lit side's wash (the paper of the wobbling edge left out: no colour of its own).
        int lit = 0;
        double worst = 0.0;
        for (std::size_t k = 0; k < result->hit_mask.size(); ++k) {
            const std::uint8_t* rgb = result->colour.data() + 3 * k;
            const auto [lo, hi] = std::minmax({rgb[0], rgb[1], rgb[2]});
            if (result->hit_mask[k] != 0 && result->image.pixels[k] > 128 && hi - lo > 64) {
                ++lit;
                worst = std::max(worst, std::abs(hue_of(rgb)));
            }
        }
        std::printf("%s: %d lit wash pixels, worst hue %.2f degrees\n",
                    result == &cpu ? "CPU" : "GPU", lit, worst);
        EXPECT_GT(lit, 1000);
        EXPECT_LE(worst, 10.0) << (result == &cpu ? "CPU" : "GPU");
    }
}

/// A box of edge 2 face-on (view 0,0 looks at its face z = 1), lit along the view alone, in
/// the default colour: one flat, uniformly lit wash.
const char* const k_box_text = "-- bbox: 1.6\nbox(x[3], a[1])\n{\n  array c[3];\n"
                               "  c = [-1, -1, -1];\n  box = hfBlock(x, c, 2, 2, 2);\n}\n";

RenderOptions box_options(const CompileResult& model) {
    RenderOptions options = options_for(model, Style::Watercolour, k_size);
    options.light = {0, 0, 100};
    options.sub_light.reset();
    return options;
}

/// The pictures of the box: its options, the GPU's and the CPU's.
struct BoxPictures {
    RenderOptions options;
    RenderResult gpu;
    RenderResult cpu;
};

BoxPictures box_pictures() {
    const CompileResult model = text_model(k_box_text);
    const RenderOptions options = box_options(model);
    return BoxPictures{options, gpu_render(model, options), render_cpu(model, options)};
}

/// The pigment's density of every pixel of a picture of the uniform colour options.colour
/// (pigment_colour inverted: the sum over the channels of log(paper / rgb) over that of the
/// absorbances); NaN for a pixel that shows no surface.
std::vector<double> densities(const RenderResult& result, const RenderOptions& options) {
    double absorbance = 0.0;
    for (int c = 0; c < 3; ++c) {
        absorbance += -std::log(std::max(0.9 * options.colour[static_cast<std::size_t>(c)], 0.02));
    }
    std::vector<double> density(result.hit_mask.size(), std::nan(""));
    for (std::size_t k = 0; k < density.size(); ++k) {
        if (result.hit_mask[k] == 0) {
            continue;
        }
        double sum = 0.0;
        for (std::size_t c = 0; c < 3; ++c) {
            const double rgb = std::max(result.colour[3 * k + c] / 255.0, 1.0 / 255.0);
            sum += std::log(k_paper_rgb[c] / rgb);
        }
        density[k] = sum / absorbance;
    }
    return density;
}

/// The distance (pixels, between centres) from every pixel to the nearest pixel that shows no
/// surface, searched within 12 pixels (13 beyond).
std::vector<double> miss_distances(const RenderResult& result) {
    const int w = result.image.width;
    const int h = result.image.height;
    std::vector<double> distance(result.hit_mask.size(), 13.0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int dy = -12; dy <= 12; ++dy) {
                for (int dx = -12; dx <= 12; ++dx) {
                    const int qx = x + dx;
                    const int qy = y + dy;
                    if (qx >= 0 && qy >= 0 && qx < w && qy < h &&
                        result.hit_mask[static_cast<std::size_t>(qy * w + qx)] == 0) {
                        double& d = distance[static_cast<std::size_t>(y * w + x)];
                        d = std::min(d, std::hypot(dx, dy));
                    }
                }
            }
        }
    }
    return distance;
}

/// The mean of `values` over the pixels whose distance lies in [lo, hi] and that are not paper
/// (density above 0.05).
double mean_within(const std::vector<double>& values, const std::vector<double>& distance,
                   double lo, double hi) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < values.size(); ++k) {
        if (distance[k] >= lo && distance[k] <= hi && !std::isnan(values[k]) && values[k] > 0.05) {
            sum += values[k];
            ++count;
        }
    }
    return count > 0 ? sum / count : std::nan("");
}

TEST(Watercolour, WetEdgesAreDarker) {
    const BoxPictures box = box_pictures();
    for (const RenderResult* result : {&box.gpu, &box.cpu}) {
        const std::vector<double> density = densities(*result, box.options);
        const std::vector<double> distance = miss_distances(*result);
        const double edge = mean_within(density, distance, 0.0, 2.0);
        const double inside = mean_within(density, distance, 6.0, 10.0);
        std::printf("%s: mean density within 2 px of the boundary %.3f, 6-10 px inside %.3f "
                    "(ratio %.3f)\n",
                    result == &box.cpu ? "CPU" : "GPU", edge, inside, edge / inside);
        EXPECT_GE(edge / inside, 1.25) << (result == &box.cpu ? "CPU" : "GPU");
    }
}

TEST(Watercolour, PaperOnlyAtTheWashsEdgeAndCreasesDarkened) {
    // The cube (three faces of one colour, lit differently): the paper of the wobbling edge
    // lies within k_wobble_pixels of the silhouette, not at the creases between the faces,
    // which are steps in the light and darken the wash instead.
    const CompileResult model = project_model("cube");
    RenderOptions options = options_for(model, Style::Watercolour, k_size);
    options.colour = {0.72, 0.36, 0.16};
    const RenderResult gpu = gpu_render(model, options);
    const RenderResult cpu = render_cpu(model, options);
    for (const RenderResult* result : {&gpu, &cpu}) {
        const std::vector<double> density = densities(*result, options);
        const std::vector<double> distance = miss_distances(*result);
        long long paper = 0;
        long long inner_paper = 0;
        for (std::size_t k = 0; k < density.size(); ++k) {
            if (!std::isnan(density[k]) && density[k] < 0.05) {
                ++paper;
                inner_paper += distance[k] > k_wobble_pixels ? 1 : 0;
            }
        }
        std::printf("%s: %lld paper pixels on the cube, %lld of them more than %.1f px inside\n",
                    result == &cpu ? "CPU" : "GPU", paper, inner_paper, k_wobble_pixels);
        EXPECT_GT(paper, 20);
        EXPECT_EQ(inner_paper, 0);
    }
}

/// A pixel's density over the mean of the 3x3 pixels around it, less 1 (its relative variation
/// from its neighbours); (x, y) must not lie on the edge of the width x width picture.
double relative_detail(const std::vector<double>& density, int width, int x, int y) {
    double mean = 0.0;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            mean += density[static_cast<std::size_t>((y + dy) * width + x + dx)];
        }
    }
    return density[static_cast<std::size_t>(y * width + x)] / (mean / 9.0) - 1.0;
}

/// Whether pixel (x, y) of a width x width picture lies off its edge and more than 8 pixels
/// inside the wash.
bool deep_inside(const std::vector<double>& distance, int width, int x, int y) {
    return x >= 1 && y >= 1 && x + 1 < width && y + 1 < width &&
           distance[static_cast<std::size_t>(y * width + x)] > 8.0;
}

/// The std of relative_detail over the pixels deep_inside the wash.
double high_frequency_std(const std::vector<double>& density, const std::vector<double>& distance,
                          int width) {
    double sum = 0.0;
    double squares = 0.0;
    int count = 0;
    for (int y = 0; y < width; ++y) {
        for (int x = 0; x < width; ++x) {
            if (deep_inside(distance, width, x, y)) {
                const double high = relative_detail(density, width, x, y);
                sum += high;
                squares += high * high;
                ++count;
            }
        }
    }
    const double mean = sum / count;
    return std::sqrt(squares / count - mean * mean);
}

TEST(Watercolour, GranulationVariesTheWashPixelByPixel) {
    const BoxPictures box = box_pictures();
    for (const RenderResult* result : {&box.gpu, &box.cpu}) {
        const double spread = high_frequency_std(densities(*result, box.options),
                                                 miss_distances(*result), result->image.width);
        std::printf("%s: std of density over its 3x3 mean, less 1, inside the wash %.4f\n",
                    result == &box.cpu ? "CPU" : "GPU", spread);
        EXPECT_GE(spread, 0.04) << (result == &box.cpu ? "CPU" : "GPU");
    }
}

/// The correlation of relative_detail of a's pixel (x + shift, y) with b's (x, y) over the
/// pixels deep_inside both washes.
double shifted_correlation(const std::vector<double>& a, const std::vector<double>& b,
                           const std::vector<double>& distance_a,
                           const std::vector<double>& distance_b, int width, int shift) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    int count = 0;
    for (int y = 0; y < width; ++y) {
        for (int x = 0; x < width; ++x) {
            if (!deep_inside(distance_a, width, x + shift, y) ||
                !deep_inside(distance_b, width, x, y)) {
                continue;
            }
            const double va = relative_detail(a, width, x + shift, y);
            const double vb = relative_detail(b, width, x, y);
            sa += va;
            sb += vb;
            saa += va * va;
            sbb += vb * vb;
            sab += va * vb;
            ++count;
        }
    }
    const double n = count;
    return (sab / n - sa / n * sb / n) /
           std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
}

TEST(Watercolour, GranulationMovesWithTheSurface) {
    const CompileResult model = text_model(k_box_text);
    const RenderOptions options = box_options(model);
    constexpr int k_shift = 5;
    RenderOptions panned = options;
    panned.pan[0] = k_shift * Camera(options).pixel_size_;
    const RenderResult still = render_cpu(model, options);
    const RenderResult moved = render_cpu(model, panned);
    const std::vector<double> a = densities(still, options);
    const std::vector<double> b = densities(moved, panned);
    const std::vector<double> distance_a = miss_distances(still);
    const std::vector<double> distance_b = miss_distances(moved);
    const double attached = shifted_correlation(a, b, distance_a, distance_b, k_size, k_shift);
    const double fixed = shifted_correlation(a, b, distance_a, distance_b, k_size, 0);
    std::printf("correlation of the high-frequency density: following the object %.3f, at the "
                "same pixels %.3f\n",
                attached, fixed);
    EXPECT_GE(attached, 0.6);
    EXPECT_LE(fixed, 0.3);
}

TEST(Watercolour, SameBytesTwiceAndTilesGiveTheWhole) {
    const CompileResult model = attributes_model("coloured_toy");
    RenderOptions options = options_for(model, Style::Watercolour, 203);
    options.height = 157;
    for (const Backend backend : {Backend::Gpu, Backend::Cpu}) {
        std::string error;
        const std::optional<RenderResult> whole =
            render_model(model, options, backend, GlApi::Egl, error);
        ASSERT_TRUE(whole) << error;
        const std::optional<RenderResult> again =
            render_model(model, options, backend, GlApi::Egl, error);
        ASSERT_TRUE(again) << error;
        EXPECT_EQ(whole->colour, again->colour);
        std::vector<std::uint8_t> tiled;
        TiledOutput output;
        output.rows = [&tiled](std::span<const std::uint8_t> rows, std::string&) {
            tiled.insert(tiled.end(), rows.begin(), rows.end());
            return true;
        };
        output.keep_svg_parts = true;
        const std::optional<TiledResult> parts =
            render_tiled(model, options, backend, GlApi::Egl, 37, output, error);
        ASSERT_TRUE(parts) << error;
        EXPECT_EQ(tiled, whole->colour) << (backend == Backend::Cpu ? "CPU" : "GPU");
        // What --svg embeds.
        EXPECT_EQ(parts->picture, whole->colour);
    }
}

} // namespace
} // namespace hf::render::test
