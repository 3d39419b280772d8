// The camera's zoom and pan (docs/rendering.md, "Camera") and the mouse controls that change
// them, checked through the rays of render::Camera: what was under the cursor stays under it.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "host/render/camera.hpp"
#include "host/viewer/camera_controls.hpp"

namespace hf::viewer {
namespace {

using render::Camera;
using render::RenderOptions;

RenderOptions sphere_options(int width, int height) {
    RenderOptions options;
    options.width = width;
    options.height = height;
    options.bbox = Bbox{{-5.5, -5.5, -5.5}, {5.5, 5.5, 5.5}};
    return options;
}

/// Distance from `point` to the line of the ray of image point (px, py).
double distance_to_ray(const RenderOptions& options, double px, double py,
                       const glm::dvec3& point) {
    const render::Ray ray = Camera(options).ray_at(px, py);
    const glm::dvec3 d = point - ray.origin;
    return glm::length(d - ray.direction * glm::dot(d, ray.direction));
}

/// The model point on the ray of image point (px, py) in the plane through the bbox centre
/// facing the camera.
glm::dvec3 point_at(const RenderOptions& options, double px, double py) {
    const Camera camera(options);
    const render::Ray ray = camera.ray_at(px, py);
    const double t = glm::dot(camera.centre_ - ray.origin, camera.forward_) /
                     glm::dot(ray.direction, camera.forward_);
    return ray.origin + ray.direction * t;
}

TEST(CameraZoomPan, DefaultsLeaveTheCameraAsBefore) {
    const Camera camera(sphere_options(100, 50));
    // s = max(11 / 100, 11 / 50) = 0.22; the box is letterboxed horizontally.
    EXPECT_DOUBLE_EQ(camera.pixel_size_, 0.22);
    EXPECT_DOUBLE_EQ(camera.left_, -11.0);
    EXPECT_DOUBLE_EQ(camera.top_, 5.5);
}

TEST(CameraZoomPan, ZoomDividesThePixelSizeAndPanMovesTheImageCentre) {
    RenderOptions options = sphere_options(100, 50);
    options.zoom = 2;
    options.pan = {1.0, -0.5};
    const Camera camera(options);
    EXPECT_DOUBLE_EQ(camera.pixel_size_, 0.11);
    EXPECT_DOUBLE_EQ(camera.left_, 1.0 - 5.5);
    EXPECT_DOUBLE_EQ(camera.top_, -0.5 + 2.75);
    EXPECT_NEAR(distance_to_ray(options, 50, 25, glm::dvec3(1.0, -0.5, 0.0)), 0.0, 1e-12);
}

TEST(CameraZoomPan, PerspectiveZoomNarrowsTheViewAndPanMovesTheEye) {
    RenderOptions options = sphere_options(80, 80);
    options.perspective_fov = 40;
    const Camera plain(options);
    options.zoom = 4;
    options.pan = {2.0, 3.0};
    const Camera camera(options);
    EXPECT_DOUBLE_EQ(camera.tan_half_fov_, plain.tan_half_fov_ / 4);
    EXPECT_NEAR(glm::length(camera.eye_ - (plain.eye_ + glm::dvec3(2.0, 3.0, 0.0))), 0.0, 1e-12);
    EXPECT_NEAR(distance_to_ray(options, 40, 40, glm::dvec3(2.0, 3.0, 0.0)), 0.0, 1e-12);
}

TEST(CameraControls, LeftDragOrbits) {
    RenderOptions options = sphere_options(100, 100);
    CameraControls controls(k_default_fov);
    controls.button(0, true, false, 10, 10);
    EXPECT_TRUE(controls.cursor_moved(20, 10, 1.0, options));
    EXPECT_DOUBLE_EQ(options.azimuth, -10 * k_orbit_degrees_per_pixel);
    EXPECT_DOUBLE_EQ(options.elevation, 0.0);
    EXPECT_TRUE(controls.cursor_moved(20, 15, 1.0, options));
    EXPECT_DOUBLE_EQ(options.elevation, 5 * k_orbit_degrees_per_pixel);
    // The elevation stops at the renderer's limit, so that dragging back responds at once.
    EXPECT_TRUE(controls.cursor_moved(20, 2000, 1.0, options));
    EXPECT_DOUBLE_EQ(options.elevation, 89.9);
    controls.button(0, false, false, 20, 2000);
    EXPECT_FALSE(controls.cursor_moved(50, 50, 1.0, options));
    EXPECT_DOUBLE_EQ(options.elevation, 89.9);
    EXPECT_EQ(options.pan[0], 0.0);
}

TEST(CameraControls, ReleasingAnotherButtonKeepsTheDrag) {
    RenderOptions options = sphere_options(100, 100);
    CameraControls controls(k_default_fov);
    controls.button(0, true, false, 0, 0);
    controls.button(1, false, false, 0, 0);
    EXPECT_TRUE(controls.cursor_moved(10, 0, 1.0, options));
    EXPECT_DOUBLE_EQ(options.azimuth, -10 * k_orbit_degrees_per_pixel);
    controls.button(5, true, false, 10, 0); // not a button the controls use
    controls.button(0, false, false, 10, 0);
    EXPECT_FALSE(controls.cursor_moved(20, 0, 1.0, options));
}

TEST(CameraControls, AzimuthWrapsAround) {
    RenderOptions options = sphere_options(100, 100);
    options.azimuth = -170;
    CameraControls controls(k_default_fov);
    controls.button(0, true, false, 0, 0);
    controls.cursor_moved(50, 0, 1.0, options); // -20 degrees
    EXPECT_NEAR(options.azimuth, 170.0, 1e-9);
}

/// A pan drag from (x0, y0) by (dx, dy) moves what was under the cursor with it.
void expect_pan_follows_cursor(RenderOptions options, int button, bool shift) {
    CameraControls controls(k_default_fov);
    const glm::dvec3 grabbed = point_at(options, 30, 40);
    controls.button(button, true, shift, 30, 40);
    EXPECT_TRUE(controls.cursor_moved(45, 32, 1.0, options));
    EXPECT_EQ(options.azimuth, 0.0);
    EXPECT_NEAR(distance_to_ray(options, 45, 32, grabbed), 0.0, 1e-9);
}

TEST(CameraControls, RightDragPans) {
    expect_pan_follows_cursor(sphere_options(100, 80), 1, false);
}

TEST(CameraControls, ShiftLeftDragPans) {
    expect_pan_follows_cursor(sphere_options(100, 80), 0, true);
}

TEST(CameraControls, PerspectivePanFollowsTheCursorAtTheCentre) {
    RenderOptions options = sphere_options(100, 80);
    options.perspective_fov = 30;
    expect_pan_follows_cursor(options, 1, false);
}

TEST(CameraControls, WheelZoomsTowardsTheCursor) {
    for (const bool perspective : {false, true}) {
        RenderOptions options = sphere_options(120, 90);
        if (perspective) {
            options.perspective_fov = 40;
        }
        CameraControls controls(k_default_fov);
        const glm::dvec3 under_cursor = point_at(options, 90, 20);
        EXPECT_TRUE(controls.scrolled(3, 90, 20, 1.0, options));
        EXPECT_NEAR(options.zoom,
                    k_zoom_per_wheel_step * k_zoom_per_wheel_step * k_zoom_per_wheel_step, 1e-12);
        EXPECT_NEAR(distance_to_ray(options, 90, 20, under_cursor), 0.0, 1e-9);
        EXPECT_TRUE(controls.scrolled(-5, 10, 80, 1.0, options));
        EXPECT_NEAR(options.zoom, 1.0 / (k_zoom_per_wheel_step * k_zoom_per_wheel_step), 1e-12);
    }
}

TEST(CameraControls, ZoomStaysInRange) {
    RenderOptions options = sphere_options(100, 100);
    CameraControls controls(k_default_fov);
    EXPECT_TRUE(controls.scrolled(1000, 50, 50, 1.0, options));
    EXPECT_DOUBLE_EQ(options.zoom, k_max_zoom);
    EXPECT_FALSE(controls.scrolled(1, 50, 50, 1.0, options));
    EXPECT_TRUE(controls.scrolled(-5000, 50, 50, 1.0, options));
    EXPECT_DOUBLE_EQ(options.zoom, k_min_zoom);
}

TEST(CameraControls, ResetGoesBackToThePapersView) {
    RenderOptions options = sphere_options(100, 100);
    options.azimuth = 30;
    options.elevation = -20;
    options.zoom = 3;
    options.pan = {1, 2};
    CameraControls(k_default_fov).reset(options);
    EXPECT_EQ(options.azimuth, 0.0);
    EXPECT_EQ(options.elevation, 0.0);
    EXPECT_EQ(options.zoom, 1.0);
    EXPECT_EQ(options.pan[0], 0.0);
    EXPECT_EQ(options.pan[1], 0.0);
}

TEST(CameraControls, ProjectionToggleRemembersTheFieldOfView) {
    RenderOptions options = sphere_options(100, 100);
    CameraControls controls(k_default_fov);
    controls.toggle_projection(options);
    ASSERT_TRUE(options.perspective_fov.has_value());
    EXPECT_EQ(*options.perspective_fov, k_default_fov);
    options.perspective_fov = 25;
    controls.toggle_projection(options);
    EXPECT_FALSE(options.perspective_fov.has_value());
    controls.toggle_projection(options);
    EXPECT_EQ(options.perspective_fov, 25.0);
}

TEST(CameraControls, MovingUntilTheCameraSettles) {
    RenderOptions options = sphere_options(100, 100);
    CameraControls controls(k_default_fov);
    EXPECT_FALSE(controls.moving(0.0));
    controls.button(0, true, false, 0, 0);
    controls.cursor_moved(1, 0, 10.0, options);
    EXPECT_TRUE(controls.moving(10.0));
    EXPECT_TRUE(controls.moving(10.0 + 0.9 * k_settle_seconds));
    EXPECT_FALSE(controls.moving(10.0 + k_settle_seconds));
    EXPECT_DOUBLE_EQ(controls.settles_at(), 10.0 + k_settle_seconds);
    // Holding the button without moving is not moving.
    EXPECT_FALSE(controls.cursor_moved(1, 0, 20.0, options));
    EXPECT_FALSE(controls.moving(20.0));
}

} // namespace
} // namespace hf::viewer
