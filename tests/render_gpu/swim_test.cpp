// Strokes that stay on the surface (--stroke-anchor surface) against the paper's strokes on the
// screen grid (--stroke-anchor screen), while the camera orbits the ant: the stroke swim of
// tests/render/stroke_swim.hpp between neighbouring frames. No lines (--lines paper,
// --threshold 0), so only strokes are compared.
//
// The README's numbers come from the disabled test (12 frames at 600x600, as
// `hfsketch render --turntable 12`):
//   render_gpu_test --gtest_also_run_disabled_tests --gtest_filter='*turntable_ant_600*'

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "host/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render/stroke_swim.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// Mean swims over the `frames` neighbouring pairs of frames `step` degrees apart (the last
/// pair back to the first when the frames go all the way round): stroke_point_swim (both ways)
/// first, stroke_swim (ink pixels) second.
std::pair<double, double> mean_swim(const CompileResult& model, int size, StrokeAnchor anchor,
                                    double step, int frames) {
    RenderOptions options = options_for(model, Style::Strokes, size);
    options.params = model.info.params.value_or(std::vector<double>{});
    options.threshold = 0;
    options.stroke_direction = StrokeDirection::Form;
    options.stroke_anchor = anchor;
    std::vector<RenderOptions> views;
    std::vector<RenderResult> results;
    const bool round = std::abs(step * frames - 360.0) < 1e-9;
    const int count = round ? frames : frames + 1;
    for (int k = 0; k < count; ++k) {
        RenderOptions view = options;
        view.azimuth = step * k;
        std::string error;
        std::optional<RenderResult> result =
            render_model(model, view, Backend::Gpu, GlApi::Egl, error);
        if (!result) {
            ADD_FAILURE() << error;
            return {1.0, 1.0};
        }
        views.push_back(view);
        results.push_back(std::move(*result));
    }
    double points = 0;
    double pixels = 0;
    for (int k = 0; k < frames; ++k) {
        const std::size_t a = static_cast<std::size_t>(k);
        const std::size_t b = static_cast<std::size_t>((k + 1) % count);
        pixels += stroke_swim(results[a], views[a], results[b], views[b]).fraction();
        points += 0.5 * (stroke_point_swim(results[a], views[a], results[b], views[b]).fraction() +
                         stroke_point_swim(results[b], views[b], results[a], views[a]).fraction());
    }
    return {points / frames, pixels / frames};
}

TEST(StrokeSwim, surface_strokes_stay_on_the_surface_in_a_small_orbit) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("ant", error);
    ASSERT_TRUE(model) << error;
    const double surface = mean_swim(*model, 240, StrokeAnchor::Surface, 5.0, 1).first;
    const double screen = mean_swim(*model, 240, StrokeAnchor::Screen, 5.0, 1).first;
    std::printf("ant 240x240, 5 degrees: strokes not found again: surface %.3f, screen %.3f\n",
                surface, screen);
    EXPECT_LT(surface, 0.75 * screen);
}

TEST(StrokeSwim, DISABLED_turntable_ant_600) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("ant", error);
    ASSERT_TRUE(model) << error;
    for (double step : {30.0, 5.0}) {
        const int frames = step == 30.0 ? 12 : 4;
        const auto surface = mean_swim(*model, 600, StrokeAnchor::Surface, step, frames);
        const auto screen = mean_swim(*model, 600, StrokeAnchor::Screen, step, frames);
        std::printf("ant 600x600, %d frames %g degrees apart: strokes not found again: surface "
                    "%.3f, screen %.3f; ink pixels lost: surface %.3f, screen %.3f\n",
                    frames, step, surface.first, screen.first, surface.second, screen.second);
    }
}

} // namespace
} // namespace hf::render::test
