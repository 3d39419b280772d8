// Regression test of the GPU renderer: every style on every project model, rendered through
// Mesa's software GL (EGL surfaceless / llvmpipe, and OSMesa on a subset) and by the CPU
// reference (render_cpu), must give the same picture.
//
// Metric: k_gpu_cpu_tolerance (gpu_test_util.hpp), the same for every model and style: at most
// 0.5% of the pixels may differ by more than 64 grey levels. On failure the actual (GPU),
// expected (CPU) and diff PNGs are written to <build>/tests/render_gpu/diffs/<suite>.<test>/.
//
// Sizes keep the suite fast, since the CPU reference interprets the model: 200x200 for the
// sphere and the cube, smaller for the models that cost more per evaluation (k_cases: from
// 128x128 for the chair to 56x56 for the tiger, so that no case takes much more than 10 s of
// CPU on one core). A model file that does not exist (yet) fails its tests.

#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/gpu_cpu_match.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// A model of models/ and the image size it is compared at.
struct ModelSize {
    const char* name;
    int size;
};

/// Prints the case as its model and size (gtest shows it for a failing test).
void PrintTo(const ModelSize& model, std::ostream* out) {
    *out << model.name << " at " << model.size << "x" << model.size;
}

constexpr ModelSize k_cases[] = {
    {"sphere", 200}, {"cube", 200}, {"chair", 128}, {"ant", 72}, {"tiger", 56}, {"loops", 72},
};

constexpr Style k_styles[] = {Style::Shaded,  Style::Silhouette, Style::Dither8,
                              Style::Dither4, Style::Random,     Style::Strokes};

using Case = std::tuple<ModelSize, Style>;

/// Renders one case on the GPU through `gl_api` and on the CPU, and compares the pictures.
void expect_case_matches_cpu(const Case& test_case, GlApi gl_api, Lines lines = Lines::Paper) {
    const auto& [model_size, style] = test_case;
    std::string error;
    const std::optional<CompileResult> model = compile_project_model(model_size.name, error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, style, model_size.size);
    options.lines = lines;
    if (lines == Lines::Contour) {
        // With the contour lines, the strokes of the defaults and surface anchors.
        options.stroke_direction = StrokeDirection::Form;
        options.stroke_anchor = StrokeAnchor::Surface;
    }
    options.params = model->info.params.value_or(std::vector<double>{});
    expect_gpu_matches_cpu(*model, options, gl_api);
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
    return std::string(std::get<0>(info.param).name) + "_" + style_name(std::get<1>(info.param));
}

class EglMatchesCpu : public testing::TestWithParam<Case> {};

TEST_P(EglMatchesCpu, render) { expect_case_matches_cpu(GetParam(), GlApi::Egl); }

INSTANTIATE_TEST_SUITE_P(AllModels, EglMatchesCpu,
                         testing::Combine(testing::ValuesIn(k_cases), testing::ValuesIn(k_styles)),
                         case_name);

// --lines contour: the line pass (lines.frag) against edges.cpp.
class EglContourMatchesCpu : public testing::TestWithParam<Case> {};

TEST_P(EglContourMatchesCpu, render) {
    expect_case_matches_cpu(GetParam(), GlApi::Egl, Lines::Contour);
}

constexpr ModelSize k_contour_cases[] = {
    {"sphere", 200}, {"cube", 200}, {"torus", 160}, {"chair", 128}, {"ant", 72},
};

INSTANTIATE_TEST_SUITE_P(Models, EglContourMatchesCpu,
                         testing::Combine(testing::ValuesIn(k_contour_cases),
                                          testing::Values(Style::Silhouette, Style::Dither8,
                                                          Style::Strokes)),
                         case_name);

/// One way of setting the options that the defaults leave untouched.
struct OptionCase {
    const char* name;
    void (*apply)(RenderOptions& options);
};

void PrintTo(const OptionCase& option, std::ostream* out) { *out << option.name; }

// Every uniform the defaults do not exercise, on a non-square image (so that a swapped x and y
// shows): the chair at 96x64.
const OptionCase k_option_cases[] = {
    {"perspective_view",
     [](RenderOptions& o) {
         o.perspective_fov = 35;
         o.azimuth = 30;
         o.elevation = 25;
     }},
    {"zoom_pan",
     [](RenderOptions& o) {
         o.zoom = 1.8;
         o.pan = {0.6, -0.4};
     }},
    {"perspective_zoom_pan",
     [](RenderOptions& o) {
         o.perspective_fov = 50;
         o.zoom = 1.5;
         o.pan = {-0.5, 0.3};
     }},
    {"lipschitz",
     [](RenderOptions& o) {
         o.marching = Marching::Lipschitz;
         o.lipschitz = 5;
     }},
    {"lights_threshold",
     [](RenderOptions& o) {
         o.light = {-40, 80, 60};
         o.sub_light.reset();
         o.threshold = 0.35;
     }},
    {"contour_perspective_width_crease",
     [](RenderOptions& o) {
         o.lines = Lines::Contour;
         o.perspective_fov = 35;
         o.azimuth = 30;
         o.elevation = 25;
         o.line_width = 3;
         o.crease_angle = 45;
     }},
    {"form_surface_crosshatch",
     [](RenderOptions& o) {
         o.stroke_direction = StrokeDirection::Form;
         o.stroke_anchor = StrokeAnchor::Surface;
         o.crosshatch = true;
         o.azimuth = 20;
     }},
    {"seed_variation_stroke_length",
     [](RenderOptions& o) {
         o.seed = 12345;
         o.variation = 20;
         o.stroke_length = 11;
     }},
};

using OptionsCase = std::tuple<OptionCase, Style>;

class EglOptionsMatchCpu : public testing::TestWithParam<OptionsCase> {};

TEST_P(EglOptionsMatchCpu, render) {
    const auto& [option, style] = GetParam();
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("chair", error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, style, 96);
    options.height = 64;
    option.apply(options);
    expect_gpu_matches_cpu(*model, options);
}

std::string options_case_name(const testing::TestParamInfo<OptionsCase>& info) {
    return std::string(std::get<0>(info.param).name) + "_" + style_name(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Chair, EglOptionsMatchCpu,
                         testing::Combine(testing::ValuesIn(k_option_cases),
                                          testing::Values(Style::Shaded, Style::Random,
                                                          Style::Strokes)),
                         options_case_name);

class OsmesaMatchesCpu : public testing::TestWithParam<Case> {};

TEST_P(OsmesaMatchesCpu, render) { expect_case_matches_cpu(GetParam(), GlApi::Osmesa); }

// OSMesa is the same Mesa driver behind another window-system layer: a subset shows that the
// context path works.
constexpr ModelSize k_osmesa_cases[] = {{"sphere", 200}, {"chair", 128}};
constexpr Style k_osmesa_styles[] = {Style::Dither4, Style::Random, Style::Strokes};

INSTANTIATE_TEST_SUITE_P(Subset, OsmesaMatchesCpu,
                         testing::Combine(testing::ValuesIn(k_osmesa_cases),
                                          testing::ValuesIn(k_osmesa_styles)),
                         case_name);

} // namespace
} // namespace hf::render::test
