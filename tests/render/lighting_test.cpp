// E from the normal, the point and the lights (docs/rendering.md).
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "host/render/lighting.hpp"

namespace hf::render {
namespace {

TEST(Lighting, LightsAreInTheViewFrameAroundTheCentre) {
    RenderOptions options;
    options.bbox.min = {-5, -5, -5};
    options.bbox.max = {5, 5, 5};
    Camera camera(options);
    Lights lights = make_lights(camera, options);
    EXPECT_EQ(lights.main, glm::dvec3(60, 60, 100));
    ASSERT_TRUE(lights.has_sub);
    EXPECT_EQ(lights.sub, glm::dvec3(60, -60, 50));

    options.bbox.min = {0, 0, 0};
    options.azimuth = 90;
    Camera side(options);
    glm::dvec3 main = make_lights(side, options).main;
    // back = +x, right = -z, up = +y, centre (2.5, 2.5, 2.5).
    EXPECT_NEAR(glm::distance(main, glm::dvec3(2.5 + 100, 2.5 + 60, 2.5 - 60)), 0, 1e-12);
}

TEST(Lighting, NoSubLightIsLambertExactly) {
    Lights lights;
    lights.main = glm::dvec3(60, 60, 100);
    const glm::dvec3 p(1, -2, 3);
    for (glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(1, 2, 2)),
                         glm::normalize(glm::dvec3(-1, -1, 0.1)), glm::dvec3(0, 0, -1)}) {
        const double expected = std::max(0.0, glm::dot(n, glm::normalize(lights.main - p)));
        EXPECT_EQ(light_intensity(n, p, lights), expected);
    }
    EXPECT_EQ(light_intensity(glm::dvec3(0, 0, -1), p, lights), 0.0);
}

TEST(Lighting, SubLightLiftsOnlyTheDark) {
    Lights lights;
    lights.main = glm::dvec3(0, 0, 100);
    lights.has_sub = true;
    lights.sub = glm::dvec3(100, 0, 0);
    const glm::dvec3 p(0.0);
    // Lit by the main light only: E = 1, never past it.
    EXPECT_DOUBLE_EQ(light_intensity(glm::dvec3(0, 0, 1), p, lights), 1.0);
    // Lit by the sub light only: E = 0.5 E_sub.
    EXPECT_DOUBLE_EQ(light_intensity(glm::dvec3(1, 0, 0), p, lights), 0.5);
    // Halfway: E_main = E_sub = cos 45; E = c + (1 - c) 0.5 c.
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 0, 1));
    const double c = std::sqrt(0.5);
    EXPECT_NEAR(light_intensity(n, p, lights), c + (1 - c) * 0.5 * c, 1e-15);
}

} // namespace
} // namespace hf::render
