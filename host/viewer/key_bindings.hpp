#pragma once
// The viewer's keys: 1..6 pick the style, T / V / D (Shift: the other way) change the
// silhouette threshold, the random-dither variation and the stroke length, S re-seeds, R and
// P change the camera (camera_controls.hpp), F12 or C take a screenshot, Esc or Q quit.

#include "host/render/render_options.hpp"
#include "host/viewer/camera_controls.hpp"

namespace hf::viewer {

/// Step of T / Shift+T on the silhouette threshold (kept in 0..1).
inline constexpr double k_threshold_step = 0.02;
/// Step of V / Shift+V on the random-dither variation (kept at 0 or more).
inline constexpr double k_variation_step = 2.0;
/// Step of D / Shift+D on the stroke length in pixels (kept in 1..64).
inline constexpr double k_stroke_length_step = 1.0;
inline constexpr double k_min_stroke_length = 1.0;
inline constexpr double k_max_stroke_length = 64.0;

/// What a key asks the viewer to do besides changing the options.
enum class KeyCommand {
    None,       ///< not one of the viewer's keys
    Redraw,     ///< the options changed: draw again
    Screenshot, ///< write what is shown to the screenshot file
    Quit,       ///< close the window
};

/// Applies the GLFW key `key` (GLFW_KEY_*) pressed or auto-repeated (`repeat`) with
/// modifiers `mods` (GLFW_MOD_*) to `options` and `camera`. Screenshot, quit, R and P act
/// only on the first press, not on auto-repeat.
KeyCommand handle_key(int key, bool repeat, int mods, render::RenderOptions& options,
                      CameraControls& camera);

} // namespace hf::viewer
