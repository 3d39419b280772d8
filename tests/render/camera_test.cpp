// The camera of docs/rendering.md: view frame, orthographic mapping and letterboxing,
// perspective, and the slab clip.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "host/render/camera.hpp"

namespace hf::render {
namespace {

RenderOptions box_options(std::array<double, 3> min, std::array<double, 3> max, int width,
                          int height) {
    RenderOptions options;
    options.bbox.min = min;
    options.bbox.max = max;
    options.width = width;
    options.height = height;
    return options;
}

TEST(Camera, FrontViewFrameIsTheWorldAxes) {
    Camera camera(box_options({-1, -1, -1}, {1, 1, 1}, 10, 10));
    EXPECT_EQ(camera.forward_, glm::dvec3(0, 0, -1));
    EXPECT_EQ(camera.right_, glm::dvec3(1, 0, 0));
    EXPECT_EQ(camera.up_, glm::dvec3(0, 1, 0));
    EXPECT_EQ(camera.back_, glm::dvec3(0, 0, 1));
}

TEST(Camera, FrontViewPixelCentresAreTheBboxGrid) {
    // x = xmin + (i + 0.5) dx, y = ymax - (j + 0.5) dy, start z = zmax, direction -z.
    const int size = 300;
    Camera camera(box_options({-5.5, -5.5, -5.5}, {5.5, 5.5, 5.5}, size, size));
    const double d = 11.0 / size;
    for (int j : {0, 1, 149, 150, 299}) {
        for (int i : {0, 7, 150, 298, 299}) {
            Ray ray = camera.ray_at(i + 0.5, j + 0.5);
            EXPECT_NEAR(ray.origin.x, -5.5 + (i + 0.5) * d, 1e-12) << i << "," << j;
            EXPECT_NEAR(ray.origin.y, 5.5 - (j + 0.5) * d, 1e-12) << i << "," << j;
            EXPECT_NEAR(ray.origin.z, 5.5, 1e-12);
            EXPECT_EQ(ray.direction, glm::dvec3(0, 0, -1));
        }
    }
}

TEST(Camera, FrontViewOffCentreBoxAndNonCubicPixels) {
    // A box of 6 x 2 x 4 (x, y, z) on 60 x 20 pixels: s = 0.1 on both axes.
    Camera camera(box_options({1, -3, 2}, {7, -1, 6}, 60, 20));
    EXPECT_DOUBLE_EQ(camera.pixel_size_, 0.1);
    Ray ray = camera.ray_at(3.5, 12.5);
    EXPECT_NEAR(ray.origin.x, 1 + 3.5 * 0.1, 1e-12);
    EXPECT_NEAR(ray.origin.y, -1 - 12.5 * 0.1, 1e-12);
    EXPECT_NEAR(ray.origin.z, 6, 1e-12);
}

TEST(Camera, LetterboxesAWideImage) {
    // A 6 x 6 box on 120 x 60 pixels: s = max(6/120, 6/60) = 0.1, the box spans pixels 30..90.
    Camera camera(box_options({-2, -1, -3}, {4, 5, 1}, 120, 60));
    EXPECT_DOUBLE_EQ(camera.pixel_size_, 0.1);
    EXPECT_NEAR(camera.ray_at(30, 0).origin.x, -2, 1e-12);
    EXPECT_NEAR(camera.ray_at(90, 0).origin.x, 4, 1e-12);
    EXPECT_NEAR(camera.ray_at(0, 0).origin.y, 5, 1e-12);
    EXPECT_NEAR(camera.ray_at(0, 60).origin.y, -1, 1e-12);
    double t0 = 0;
    double t1 = 0;
    glm::dvec3 normal(0.0);
    const Camera& c = camera;
    EXPECT_FALSE(clip_to_box(c.ray_at(10.5, 30.5), c.box_min_, c.box_max_, t0, t1, normal));
    EXPECT_TRUE(clip_to_box(c.ray_at(60.5, 30.5), c.box_min_, c.box_max_, t0, t1, normal));
}

TEST(Camera, LetterboxesATallImage) {
    Camera camera(box_options({-3, -3, -3}, {3, 3, 3}, 60, 120));
    EXPECT_DOUBLE_EQ(camera.pixel_size_, 0.1);
    EXPECT_NEAR(camera.ray_at(0, 30).origin.y, 3, 1e-12);
    EXPECT_NEAR(camera.ray_at(0, 90).origin.y, -3, 1e-12);
    EXPECT_NEAR(camera.ray_at(0, 0).origin.x, -3, 1e-12);
}

TEST(Camera, SideViewLooksAlongMinusX) {
    RenderOptions options = box_options({-1, -1, -1}, {1, 1, 1}, 10, 10);
    options.azimuth = 90;
    Camera camera(options);
    EXPECT_NEAR(glm::distance(camera.back_, glm::dvec3(1, 0, 0)), 0, 1e-15);
    EXPECT_NEAR(glm::distance(camera.right_, glm::dvec3(0, 0, -1)), 0, 1e-15);
    EXPECT_NEAR(glm::distance(camera.up_, glm::dvec3(0, 1, 0)), 0, 1e-15);
    Ray ray = camera.ray_at(5, 5);
    EXPECT_NEAR(glm::distance(ray.origin, glm::dvec3(1, 0, 0)), 0, 1e-12);
}

TEST(Camera, ElevationIsClamped) {
    RenderOptions options = box_options({-1, -1, -1}, {1, 1, 1}, 10, 10);
    options.elevation = 90;
    Camera camera(options);
    EXPECT_NEAR(camera.back_.y, std::sin(89.9 * std::numbers::pi / 180.0), 1e-15);
    EXPECT_NEAR(glm::length(camera.right_), 1, 1e-15);
    EXPECT_NEAR(glm::dot(camera.right_, camera.up_), 0, 1e-15);
}

TEST(Camera, PerspectiveEyeAndFieldOfView) {
    RenderOptions options = box_options({-1, -2, -3}, {1, 2, 3}, 200, 100);
    options.perspective_fov = 40;
    Camera camera(options);
    const double radius = std::sqrt(4.0 + 16.0 + 36.0) / 2;
    const double half = 20 * std::numbers::pi / 180;
    EXPECT_NEAR(glm::distance(camera.eye_, glm::dvec3(0, 0, radius / std::sin(half))), 0, 1e-12);
    EXPECT_NEAR(glm::distance(camera.ray_at(100, 50).direction, glm::dvec3(0, 0, -1)), 0, 1e-15);
    // The top edge is FOV / 2 above the axis; the right edge W / H times as far on the plane.
    Ray top = camera.ray_at(100, 0);
    EXPECT_NEAR(std::acos(-top.direction.z), half, 1e-12);
    EXPECT_GT(top.direction.y, 0);
    Ray right = camera.ray_at(200, 50);
    EXPECT_NEAR(right.direction.x / -right.direction.z, 2 * std::tan(half), 1e-12);
}

TEST(ClipToBox, EntersThroughTheNearFace) {
    glm::dvec3 lo(-1, -1, -1);
    glm::dvec3 hi(1, 1, 1);
    double t0 = 0;
    double t1 = 0;
    glm::dvec3 normal(0.0);
    ASSERT_TRUE(clip_to_box({{0.5, 0.25, 10}, {0, 0, -1}}, lo, hi, t0, t1, normal));
    EXPECT_DOUBLE_EQ(t0, 9);
    EXPECT_DOUBLE_EQ(t1, 11);
    EXPECT_EQ(normal, glm::dvec3(0, 0, 1));
    ASSERT_TRUE(clip_to_box({{-5, 0, 0}, {1, 0, 0}}, lo, hi, t0, t1, normal));
    EXPECT_DOUBLE_EQ(t0, 4);
    EXPECT_DOUBLE_EQ(t1, 6);
    EXPECT_EQ(normal, glm::dvec3(-1, 0, 0));
    const glm::dvec3 diagonal = glm::normalize(glm::dvec3(1, -2, 0.5));
    ASSERT_TRUE(
        clip_to_box({glm::dvec3(0.2, 0.9, 0) - diagonal * 5.0, diagonal}, lo, hi, t0, t1, normal));
    EXPECT_EQ(normal, glm::dvec3(0, 1, 0));
}

TEST(ClipToBox, MissesAndInsideOrigins) {
    glm::dvec3 lo(-1, -1, -1);
    glm::dvec3 hi(1, 1, 1);
    double t0 = 0;
    double t1 = 0;
    glm::dvec3 normal(0.0);
    EXPECT_FALSE(clip_to_box({{2, 0, 10}, {0, 0, -1}}, lo, hi, t0, t1, normal));
    EXPECT_FALSE(clip_to_box({{0, 0, 10}, {0, 0, 1}}, lo, hi, t0, t1, normal));
    EXPECT_FALSE(
        clip_to_box({{-5, 3, 0}, glm::normalize(glm::dvec3(1, 0.1, 0))}, lo, hi, t0, t1, normal));
    ASSERT_TRUE(clip_to_box({{0, 0, 0}, {0, 1, 0}}, lo, hi, t0, t1, normal));
    EXPECT_EQ(t0, 0);
    EXPECT_DOUBLE_EQ(t1, 1);
    EXPECT_EQ(normal, glm::dvec3(0, -1, 0));
}

} // namespace
} // namespace hf::render
