#pragma once
// Mouse input to the camera fields of RenderOptions: left drag orbits around the bbox centre
// (azimuth, elevation), right drag or shift + left drag pans, the wheel zooms towards the
// cursor; R resets to the paper's view along -z, P toggles orthographic / perspective.
// Positions are framebuffer pixels (x right, y down from the top-left corner); times are
// seconds on any steady clock.

#include <optional>

#include "host/render/render_options.hpp"

namespace hf::viewer {

/// Degrees of azimuth or elevation per pixel of left drag.
inline constexpr double k_orbit_degrees_per_pixel = 0.4;
/// Zoom factor per wheel step (one notch of a mouse wheel).
inline constexpr double k_zoom_per_wheel_step = 1.1;
/// Range of RenderOptions::zoom the wheel stays within.
inline constexpr double k_min_zoom = 0.05;
inline constexpr double k_max_zoom = 1000.0;
/// Field of view P switches to when the command line gave no --perspective (degrees).
inline constexpr double k_default_fov = 40.0;
/// How long after the last camera change the camera still counts as moving (seconds).
inline constexpr double k_settle_seconds = 0.15;

/// Model units that one pixel spans at the depth of the image centre (the orthographic pixel
/// size; for perspective, at the bbox centre's distance from the eye), for `options`.
double units_per_pixel(const render::RenderOptions& options);

/// The camera state of the viewer between input events: which drag is active, where the
/// cursor was, when the camera last changed.
class CameraControls {
  public:
    /// `perspective_fov` is the field of view P switches to (the command line's --perspective,
    /// else k_default_fov).
    explicit CameraControls(double perspective_fov) : perspective_fov_(perspective_fov) {}

    /// A mouse button went down (`pressed`) or up at (x, y). Button 0 is left, 1 right; `shift`
    /// tells whether Shift was held. Other buttons are ignored. Pressing starts a drag (which
    /// replaces one in progress); releasing the button that started it ends it.
    void button(int button, bool pressed, bool shift, double x, double y);

    /// The cursor moved to (x, y) at `now`. Returns true when a drag changed `options`.
    bool cursor_moved(double x, double y, double now, render::RenderOptions& options);

    /// The wheel turned by `steps` notches (positive: away from the user, zoom in) with the
    /// cursor at (x, y) at `now`; the point under the cursor stays there. Returns true when
    /// `options` changed.
    bool scrolled(double steps, double x, double y, double now, render::RenderOptions& options);

    /// R: the paper's view along -z (azimuth 0, elevation 0), no pan, zoom 1.
    void reset(render::RenderOptions& options) const;

    /// P: orthographic becomes perspective with the remembered field of view, and back.
    void toggle_projection(render::RenderOptions& options);

    /// Whether the camera changed less than k_settle_seconds before `now` (the viewer draws at
    /// half resolution then).
    bool moving(double now) const;

    /// When moving() turns false, in the clock of `now`; meaningless while not moving.
    double settles_at() const { return last_change_ + k_settle_seconds; }

  private:
    enum class Drag { None, Orbit, Pan };

    Drag drag_ = Drag::None;
    /// The button that started the drag; releasing another one does not end it.
    int drag_button_ = -1;
    double last_x_ = 0;
    double last_y_ = 0;
    /// When the camera last changed; far in the past before the first change.
    double last_change_ = -1e30;
    double perspective_fov_;
};

} // namespace hf::viewer
