// Closed-form checks of the camera and marching paths that the sphere tests do not cover:
// perspective, Lipschitz marching, cut hits where the bbox clips an unbounded solid, and views
// that the sphere's symmetry makes identical.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/cpu_reference/marching.hpp"
#include "tests/render/image_diff.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {
namespace {

/// Hit pixels expected for the sphere of radius 5 at the centre of a perspective view: a disk
/// of angular radius asin(R / d) around the axis, d the eye distance.
double perspective_disk_pixels(double fov_degrees, int size) {
    const double half = fov_degrees * std::numbers::pi / 360.0;
    const double distance = (std::sqrt(3.0) * 5.5) / std::sin(half);
    const double angle = std::asin(5.0 / distance);
    const double radius_pixels = std::tan(angle) / std::tan(half) * (size / 2.0);
    return std::numbers::pi * radius_pixels * radius_pixels;
}

TEST(RenderPaths, PerspectiveSphereDiskArea) {
    const CompileResult model = compile_model("sphere.hf");
    RenderOptions options = options_for(model, Style::Silhouette, 200);
    options.perspective_fov = 30;
    const RenderResult interval = render_cpu(model, options, 2);
    const double expected = perspective_disk_pixels(30, 200);
    EXPECT_NEAR(static_cast<double>(interval.stats.hits), expected, 0.01 * expected);

    options.marching = Marching::Lipschitz;
    options.lipschitz = 30;
    const RenderResult lipschitz = render_cpu(model, options, 2);
    EXPECT_NEAR(static_cast<double>(lipschitz.stats.hits), expected, 0.01 * expected);
    EXPECT_TRUE(images_match(lipschitz.image, interval.image, ImageTolerance{0, 0.002},
                             diff_folder(diff_root())));
}

TEST(RenderPaths, OrthographicSphereDiskArea) {
    const CompileResult model = compile_model("sphere.hf");
    const RenderResult result = render_cpu(model, options_for(model, Style::Silhouette, 200), 2);
    const double radius_pixels = 5.0 / (11.0 / 200);
    const double expected = std::numbers::pi * radius_pixels * radius_pixels;
    EXPECT_NEAR(static_cast<double>(result.stats.hits), expected, 0.005 * expected);
    EXPECT_EQ(result.stats.pixels, 200 * 200);
    EXPECT_GT(result.stats.mean_steps, 1.0);
    // A hit evaluates at least its grid point and the bisections.
    EXPECT_GE(result.stats.max_steps, k_bisections + 1);
    EXPECT_GT(result.stats.field_evaluations, result.stats.hits * 6);
}

TEST(RenderPaths, CutHitsUseTheEnteredFaceNormal) {
    // y >= 0 inside, clipped by the box [-1, 1]^3: the upper half is a cut hit on the z = 1 face
    // (normal +z), the lower half is background.
    const CompileResult model =
        compile_text("-- bbox: 1\nmy_model(x[3], a[1]) { my_model = x[2]; }\n");
    RenderOptions options = options_for(model, Style::Shaded, 64);
    options.sub_light = std::nullopt;
    const RenderResult result = render_cpu(model, options, 2);
    for (int j = 0; j < 64; ++j) {
        for (int i = 0; i < 64; ++i) {
            const double x = -1 + (i + 0.5) / 32.0;
            const double y = 1 - (j + 0.5) / 32.0;
            int expected = 255;
            if (y >= 0) {
                const glm::dvec3 p(x, y, 1);
                const double e = std::max(0.0, glm::normalize(glm::dvec3(60, 60, 100) - p).z);
                expected = static_cast<int>(std::floor(255 * e + 0.5));
            }
            EXPECT_NEAR(result.image.at(i, j), expected, 1) << i << "," << j;
        }
    }
    EXPECT_EQ(result.stats.hits, 64 * 32);

    // The cut face is seen head on: no silhouette anywhere.
    options.style = Style::Silhouette;
    const RenderResult lines = render_cpu(model, options, 2);
    for (std::uint8_t grey : lines.image.pixels) {
        ASSERT_EQ(grey, 255);
    }
}

TEST(RenderPaths, QuarterTurnsOfTheSphereLookTheSame) {
    // The sphere and its cubic bbox are symmetric and the lights turn with the camera.
    const CompileResult model = compile_model("sphere.hf");
    RenderOptions options = options_for(model, Style::Dither8, 160);
    const RenderResult front = render_cpu(model, options, 2);
    for (double azimuth : {90.0, 270.0}) {
        options.azimuth = azimuth;
        const RenderResult side = render_cpu(model, options, 2);
        EXPECT_TRUE(images_match(side.image, front.image, ImageTolerance{0, 0.002},
                                 diff_folder(diff_root()) + "_" + std::to_string(int(azimuth))))
            << "azimuth " << azimuth;
    }
}

} // namespace
} // namespace hf::render::test
