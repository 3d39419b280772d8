#pragma once
// What the H overlay draws, as triangles: a dark panel and the list of keys (key_help()) in
// white, two columns (the keys, what they do), the letters made of quads by stb_easy_font.

#include <vector>

#include "host/viewer/key_bindings.hpp"

namespace hf::viewer {

/// Grey of the panel and of the letters (0 black, 1 white).
inline constexpr float k_overlay_panel_grey = 0.12f;
inline constexpr float k_overlay_text_grey = 1.0f;
/// Layout in font pixels (before the overlay's scale): the panel's margin around the text, the
/// height of a row of text and the gap between the two columns.
inline constexpr float k_overlay_margin = 6.0f;
inline constexpr float k_overlay_row_height = 12.0f;
inline constexpr float k_overlay_column_gap = 12.0f;

/// One vertex: position in font pixels from the panel's top-left corner (x right, y down) and
/// grey. Four floats, as the shader's std430 vec4 array reads them.
struct OverlayVertex {
    float x = 0;
    float y = 0;
    float grey = 0;
    float unused = 0;
};

/// The overlay: triangles (three vertices each), the panel's first, and the panel's size.
struct OverlayGeometry {
    std::vector<OverlayVertex> triangles;
    float width = 0;
    float height = 0;
};

/// The triangles that list `rows`: row k's text lies between y = margin + k * row height and
/// the row below.
OverlayGeometry key_overlay_geometry(const std::vector<KeyHelp>& rows);

} // namespace hf::viewer
