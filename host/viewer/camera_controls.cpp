#include "host/viewer/camera_controls.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "host/render/camera.hpp"

namespace hf::viewer {

namespace {

/// The renderer clamps the elevation to this (camera.cpp); the drag stops there too, so that
/// dragging back responds at once.
constexpr double k_max_elevation = 89.9;

/// Moves the image centre by (dx, dy) pixels (x right, y down) in the view plane.
void pan_by_pixels(double dx, double dy, render::RenderOptions& options) {
    const double units = units_per_pixel(options);
    options.pan[0] += dx * units;
    options.pan[1] -= dy * units;
}

} // namespace

double units_per_pixel(const render::RenderOptions& options) {
    const render::Camera camera(options);
    if (!camera.perspective_) {
        return camera.pixel_size_;
    }
    // The image plane spans 2 tan(FOV / 2) / zoom at unit distance over the image height.
    const double distance = glm::dot(camera.centre_ - camera.eye_, camera.forward_);
    return 2.0 * camera.tan_half_fov_ * distance / static_cast<double>(camera.height_);
}

void CameraControls::button(int button, bool pressed, bool shift, double x, double y) {
    if (button != 0 && button != 1) {
        return;
    }
    if (!pressed) {
        if (button == drag_button_) {
            drag_ = Drag::None;
        }
        return;
    }
    drag_ = (button == 1 || shift) ? Drag::Pan : Drag::Orbit;
    drag_button_ = button;
    last_x_ = x;
    last_y_ = y;
}

bool CameraControls::cursor_moved(double x, double y, double now, render::RenderOptions& options) {
    const double dx = x - last_x_;
    const double dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    if (drag_ == Drag::None || (dx == 0 && dy == 0)) {
        return false;
    }
    if (drag_ == Drag::Orbit) {
        // Dragging right turns the model's left side towards the viewer (the camera moves to
        // -x); dragging down shows more of its top.
        options.azimuth = std::remainder(options.azimuth - dx * k_orbit_degrees_per_pixel, 360.0);
        options.elevation = std::clamp(options.elevation + dy * k_orbit_degrees_per_pixel,
                                       -k_max_elevation, k_max_elevation);
    } else {
        // The model follows the cursor: the image centre moves the other way.
        pan_by_pixels(-dx, -dy, options);
    }
    last_change_ = now;
    return true;
}

bool CameraControls::scrolled(double steps, double x, double y, double now,
                              render::RenderOptions& options) {
    const double zoom =
        std::clamp(options.zoom * std::pow(k_zoom_per_wheel_step, steps), k_min_zoom, k_max_zoom);
    if (zoom == options.zoom) {
        return false;
    }
    // The point under the cursor is (x - W/2, y - H/2) pixels from the image centre; keep it
    // there by moving the centre by that offset times the change of the pixel size.
    const double before = units_per_pixel(options);
    const double after = before * options.zoom / zoom;
    const double dx = x - 0.5 * static_cast<double>(options.width);
    const double dy = y - 0.5 * static_cast<double>(options.height);
    options.pan[0] += dx * (before - after);
    options.pan[1] -= dy * (before - after);
    options.zoom = zoom;
    last_change_ = now;
    return true;
}

void CameraControls::reset(render::RenderOptions& options) const {
    options.azimuth = 0;
    options.elevation = 0;
    options.pan = {0, 0};
    options.zoom = 1;
}

void CameraControls::toggle_projection(render::RenderOptions& options) {
    if (options.perspective_fov) {
        perspective_fov_ = *options.perspective_fov;
        options.perspective_fov.reset();
    } else {
        options.perspective_fov = perspective_fov_;
    }
}

bool CameraControls::moving(double now) const { return now - last_change_ < k_settle_seconds; }

} // namespace hf::viewer
