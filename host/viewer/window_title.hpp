#pragma once
// The viewer's window title: the model, the style and its settings, the last frame's time.

#include <optional>
#include <string>

#include "host/render/render_options.hpp"

namespace hf::viewer {

/// What the title shows besides the options.
struct TitleStatus {
    /// The model file's name (without its folder).
    std::string model;
    /// Milliseconds of the last draw (the renderer's passes, GPU finished); nullopt before it.
    std::optional<double> frame_ms;
    /// The last draw was at half resolution (the camera is moving).
    bool preview = false;
    /// The last reload failed: the window still shows the last good model.
    bool error = false;
};

/// "hfsketch view: sphere.hf | strokes | view 0,0 | threshold 0.20 | variation 10 | seed 1 |
/// stroke 8 px | direction form, hatch 45 | anchor surface | lines contour 2 px, crease 60 |
/// H: keys | 12.3 ms" (the view as --view AZ,EL takes it; " | crosshatch" after the anchor with
/// crosshatching; "direction paper" and "lines paper" without the settings they ignore), with
/// " | preview" at half resolution and " | error" after a failed reload.
std::string window_title(const render::RenderOptions& options, const TitleStatus& status);

} // namespace hf::viewer
