#include "host/viewer/key_bindings.hpp"

#include <algorithm>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace hf::viewer {

namespace {

using render::Style;

/// The styles of keys 1..6, in the order of `--style`'s list.
constexpr Style k_style_keys[] = {Style::Shaded,  Style::Silhouette, Style::Dither8,
                                  Style::Dither4, Style::Random,     Style::Strokes};

/// `value` moved by `step` up (or down with Shift) and kept in [low, high].
double stepped(double value, double step, bool shift, double low, double high) {
    return std::clamp(value + (shift ? -step : step), low, high);
}

} // namespace

KeyCommand handle_key(int key, bool repeat, int mods, render::RenderOptions& options,
                      CameraControls& camera) {
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_6) {
        options.style = k_style_keys[key - GLFW_KEY_1];
        return KeyCommand::Redraw;
    }
    switch (key) {
    case GLFW_KEY_T:
        options.threshold = stepped(options.threshold, k_threshold_step, shift, 0.0, 1.0);
        return KeyCommand::Redraw;
    case GLFW_KEY_V:
        options.variation = stepped(options.variation, k_variation_step, shift, 0.0, 1e9);
        return KeyCommand::Redraw;
    case GLFW_KEY_D:
        options.stroke_length = stepped(options.stroke_length, k_stroke_length_step, shift,
                                        k_min_stroke_length, k_max_stroke_length);
        return KeyCommand::Redraw;
    case GLFW_KEY_S:
        options.seed += 1;
        return KeyCommand::Redraw;
    default:
        break;
    }
    if (repeat) {
        return KeyCommand::None;
    }
    switch (key) {
    case GLFW_KEY_R:
        camera.reset(options);
        return KeyCommand::Redraw;
    case GLFW_KEY_P:
        camera.toggle_projection(options);
        return KeyCommand::Redraw;
    case GLFW_KEY_F12:
    case GLFW_KEY_C:
        return KeyCommand::Screenshot;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
        return KeyCommand::Quit;
    default:
        return KeyCommand::None;
    }
}

} // namespace hf::viewer
