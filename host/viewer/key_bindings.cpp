#include "host/viewer/key_bindings.hpp"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace hf::viewer {

namespace {

using render::RenderOptions;
using render::Style;

/// The styles of keys 1..9, in the order of `--style`'s list.
constexpr Style k_style_keys[] = {Style::Shaded,       Style::Silhouette,  Style::Dither8,
                                  Style::Dither4,      Style::Random,      Style::Strokes,
                                  Style::ColourPencil, Style::Watercolour, Style::Brush};

/// `value` moved by `step` up (or down with Shift) and kept in [low, high].
double stepped(double value, double step, bool shift, double low, double high) {
    return std::clamp(value + (shift ? -step : step), low, high);
}

/// What pressing a key of a row does: `key` is the one pressed.
using KeyAction = KeyCommand (*)(int key, bool shift, RenderOptions& options,
                                 CameraControls& camera);

/// One row of the table: its keys (up to two, or the range first..last), whether it acts on
/// auto-repeat, what the list of keys says and what it does.
struct KeyRow {
    int first;
    int last;  ///< == first for one key
    int alias; ///< a second key doing the same; 0: none
    bool repeats;
    const char* label;
    const char* what;
    KeyAction action;

    bool matches(int key) const { return (key >= first && key <= last) || key == alias; }
};

KeyCommand redraw() { return KeyCommand::Redraw; }

// Each key once, in the order of the list H shows.
constexpr KeyRow k_keys[] = {
    {GLFW_KEY_1, GLFW_KEY_6, 0, true, "1-6",
     "style: shaded, silhouette, dither8, dither4, random, strokes",
     [](int key, bool, RenderOptions& o, CameraControls&) {
         o.style = k_style_keys[key - GLFW_KEY_1];
         return redraw();
     }},
    {GLFW_KEY_7, GLFW_KEY_9, 0, true, "7-9", "colour style: colour-pencil, watercolour, brush",
     [](int key, bool, RenderOptions& o, CameraControls&) {
         o.style = k_style_keys[key - GLFW_KEY_1];
         return redraw();
     }},
    {GLFW_KEY_T, GLFW_KEY_T, 0, true, "T / Shift+T", "silhouette threshold up / down",
     [](int, bool shift, RenderOptions& o, CameraControls&) {
         o.threshold = stepped(o.threshold, k_threshold_step, shift, 0.0, 1.0);
         return redraw();
     }},
    {GLFW_KEY_V, GLFW_KEY_V, 0, true, "V / Shift+V", "random-dither variation up / down",
     [](int, bool shift, RenderOptions& o, CameraControls&) {
         o.variation = stepped(o.variation, k_variation_step, shift, 0.0, 1e9);
         return redraw();
     }},
    {GLFW_KEY_S, GLFW_KEY_S, 0, true, "S", "new random seed",
     [](int, bool, RenderOptions& o, CameraControls&) {
         o.seed += 1;
         return redraw();
     }},
    {GLFW_KEY_D, GLFW_KEY_D, 0, true, "D / Shift+D", "stroke length up / down",
     [](int, bool shift, RenderOptions& o, CameraControls&) {
         o.stroke_length = stepped(o.stroke_length, k_stroke_length_step, shift,
                                   k_min_stroke_length, k_max_stroke_length);
         return redraw();
     }},
    {GLFW_KEY_O, GLFW_KEY_O, 0, false, "O", "stroke direction: form / paper",
     [](int, bool, RenderOptions& o, CameraControls&) {
         o.stroke_direction = o.stroke_direction == render::StrokeDirection::Form
                                  ? render::StrokeDirection::Paper
                                  : render::StrokeDirection::Form;
         return redraw();
     }},
    {GLFW_KEY_A, GLFW_KEY_A, 0, true, "A / Shift+A", "hatch angle turned by 15 degrees",
     [](int, bool shift, RenderOptions& o, CameraControls&) {
         const double turned = o.hatch_angle + (shift ? -k_hatch_angle_step : k_hatch_angle_step);
         o.hatch_angle = turned - 360.0 * std::floor(turned / 360.0);
         return redraw();
     }},
    {GLFW_KEY_N, GLFW_KEY_N, 0, false, "N", "stroke anchor: surface / screen",
     [](int, bool, RenderOptions& o, CameraControls&) {
         o.stroke_anchor = o.stroke_anchor == render::StrokeAnchor::Surface
                               ? render::StrokeAnchor::Screen
                               : render::StrokeAnchor::Surface;
         return redraw();
     }},
    {GLFW_KEY_X, GLFW_KEY_X, 0, false, "X", "crosshatching on / off",
     [](int, bool, RenderOptions& o, CameraControls&) {
         o.crosshatch = !o.crosshatch;
         return redraw();
     }},
    {GLFW_KEY_L, GLFW_KEY_L, 0, false, "L", "lines: contour / paper",
     [](int, bool, RenderOptions& o, CameraControls&) {
         o.lines =
             o.lines == render::Lines::Contour ? render::Lines::Paper : render::Lines::Contour;
         return redraw();
     }},
    {GLFW_KEY_W, GLFW_KEY_W, 0, true, "W / Shift+W", "line width up / down (contour lines)",
     [](int, bool shift, RenderOptions& o, CameraControls&) {
         o.line_width = stepped(o.line_width, k_line_width_step, shift, 1.0, 16.0);
         return redraw();
     }},
    {GLFW_KEY_E, GLFW_KEY_E, 0, true, "E / Shift+E", "crease angle up / down (contour lines)",
     [](int, bool shift, RenderOptions& o, CameraControls&) {
         o.crease_angle = stepped(o.crease_angle, k_crease_angle_step, shift, 0.0, 180.0);
         return redraw();
     }},
    {GLFW_KEY_R, GLFW_KEY_R, 0, false, "R", "reset the camera",
     [](int, bool, RenderOptions& o, CameraControls& camera) {
         camera.reset(o);
         return redraw();
     }},
    {GLFW_KEY_P, GLFW_KEY_P, 0, false, "P", "perspective / orthographic",
     [](int, bool, RenderOptions& o, CameraControls& camera) {
         camera.toggle_projection(o);
         return redraw();
     }},
    {GLFW_KEY_C, GLFW_KEY_C, GLFW_KEY_F12, false, "C or F12", "screenshot",
     [](int, bool, RenderOptions&, CameraControls&) { return KeyCommand::Screenshot; }},
    {GLFW_KEY_H, GLFW_KEY_H, 0, false, "H", "show / hide this list",
     [](int, bool, RenderOptions&, CameraControls&) { return KeyCommand::ToggleHelp; }},
    {GLFW_KEY_Q, GLFW_KEY_Q, GLFW_KEY_ESCAPE, false, "Q or Esc", "quit",
     [](int, bool, RenderOptions&, CameraControls&) { return KeyCommand::Quit; }},
};

} // namespace

KeyCommand handle_key(int key, bool repeat, int mods, RenderOptions& options,
                      CameraControls& camera) {
    for (const KeyRow& row : k_keys) {
        if (row.matches(key)) {
            if (repeat && !row.repeats) {
                return KeyCommand::None;
            }
            return row.action(key, (mods & GLFW_MOD_SHIFT) != 0, options, camera);
        }
    }
    return KeyCommand::None;
}

std::vector<KeyHelp> key_help() {
    std::vector<KeyHelp> rows;
    for (const KeyRow& row : k_keys) {
        KeyHelp help{{}, row.label, row.what};
        for (int key = row.first; key <= row.last; ++key) {
            help.keys.push_back(key);
        }
        if (row.alias != 0) {
            help.keys.push_back(row.alias);
        }
        rows.push_back(std::move(help));
    }
    return rows;
}

} // namespace hf::viewer
