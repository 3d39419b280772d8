#pragma once
// The viewer's keys, one table (key_bindings.cpp) that handle_key acts on and the H overlay
// lists (key_help()): 1..6 pick the style; T / V / D / W / E / A (Shift: the other way) change
// the silhouette threshold, the random-dither variation, the stroke length, the line width, the
// crease angle and the hatch angle; L, O, N and X switch the lines, the stroke direction, the
// stroke anchor and crosshatching; S re-seeds; R and P change the camera
// (camera_controls.hpp); H shows or hides the list of keys; F12 or C take a screenshot; Esc or
// Q quit.

#include <string>
#include <vector>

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
/// Step of W / Shift+W on the line width in pixels (kept in 1..16, as --line-width).
inline constexpr double k_line_width_step = 1.0;
/// Step of E / Shift+E on the crease angle in degrees (kept in 0..180, as --crease-angle).
inline constexpr double k_crease_angle_step = 5.0;
/// Step of A / Shift+A on the hatch angle in degrees (kept in 0..360, turning round).
inline constexpr double k_hatch_angle_step = 15.0;

/// What a key asks the viewer to do besides changing the options.
enum class KeyCommand {
    None,       ///< not one of the viewer's keys
    Redraw,     ///< the options changed: draw again
    Screenshot, ///< write what is shown to the screenshot file
    ToggleHelp, ///< show or hide the list of keys over the picture
    Quit,       ///< close the window
};

/// Applies the GLFW key `key` (GLFW_KEY_*) pressed or auto-repeated (`repeat`) with
/// modifiers `mods` (GLFW_MOD_*) to `options` and `camera`. Only the keys that step a value
/// act on auto-repeat; the others act on the first press.
KeyCommand handle_key(int key, bool repeat, int mods, render::RenderOptions& options,
                      CameraControls& camera);

/// One row of the list of keys.
struct KeyHelp {
    /// The GLFW keys of the row (GLFW_KEY_*).
    std::vector<int> keys;
    /// The keys as a person reads them: "T / Shift+T", "1-6", "C or F12".
    std::string label;
    /// What they do: "silhouette threshold up / down (--threshold)".
    std::string what;
};

/// Every key handle_key acts on, in the order of the list H shows.
std::vector<KeyHelp> key_help();

} // namespace hf::viewer
