#include "host/viewer/key_overlay_geometry.hpp"

#include <algorithm>
#include <string>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace hf::viewer {

namespace {

/// stb_easy_font's vertex: x, y, z and an RGBA colour (ignored here).
struct FontVertex {
    float x;
    float y;
    float z;
    unsigned char colour[4];
};

/// The rectangle (x0, y0)-(x1, y1) as two triangles of `grey`.
void add_rectangle(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1,
                   float grey) {
    const OverlayVertex corners[] = {
        {x0, y0, grey, 0}, {x1, y0, grey, 0}, {x1, y1, grey, 0},
        {x0, y0, grey, 0}, {x1, y1, grey, 0}, {x0, y1, grey, 0},
    };
    out.insert(out.end(), std::begin(corners), std::end(corners));
}

/// The letters of `text` with their top-left corner at (x, y), as triangles.
void add_text(std::vector<OverlayVertex>& out, float x, float y, std::string text) {
    // stb_easy_font uses about 270 bytes a character.
    std::vector<FontVertex> quads(text.size() * 64 + 64);
    const int count = stb_easy_font_print(x, y, text.data(), nullptr, quads.data(),
                                          static_cast<int>(quads.size() * sizeof(FontVertex)));
    for (int q = 0; q < count; ++q) {
        const FontVertex* v = &quads[static_cast<std::size_t>(q) * 4];
        add_rectangle(out, v[0].x, v[0].y, v[2].x, v[2].y, k_overlay_text_grey);
    }
}

int text_width(std::string text) { return stb_easy_font_width(text.data()); }

} // namespace

OverlayGeometry key_overlay_geometry(const std::vector<KeyHelp>& rows) {
    float label_width = 0;
    float what_width = 0;
    for (const KeyHelp& row : rows) {
        label_width = std::max(label_width, static_cast<float>(text_width(row.label)));
        what_width = std::max(what_width, static_cast<float>(text_width(row.what)));
    }
    OverlayGeometry geometry;
    geometry.width = 2 * k_overlay_margin + label_width + k_overlay_column_gap + what_width;
    geometry.height = 2 * k_overlay_margin + k_overlay_row_height * static_cast<float>(rows.size());
    add_rectangle(geometry.triangles, 0, 0, geometry.width, geometry.height, k_overlay_panel_grey);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const float y = k_overlay_margin + k_overlay_row_height * static_cast<float>(k);
        add_text(geometry.triangles, k_overlay_margin, y, rows[k].label);
        add_text(geometry.triangles, k_overlay_margin + label_width + k_overlay_column_gap, y,
                 rows[k].what);
    }
    return geometry;
}

} // namespace hf::viewer
