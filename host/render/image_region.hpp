#pragma once
// Parts of an image, for rendering a picture in tiles (docs/rendering.md, "Posters"): the
// region a tile keeps, and the window its passes must draw for every kept pixel to come out as
// in the whole picture.

#include <cstddef>
#include <vector>

#include "host/render/render_options.hpp"

namespace hf::render {

/// A rectangle of the image of a RenderOptions, in pixels (x right, y down from the top-left
/// corner): columns x .. x + width - 1, rows y .. y + height - 1.
struct ImageRegion {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;

    int right() const { return x + width; }
    int bottom() const { return y + height; }
    bool contains(int px, int py) const {
        return px >= x && py >= y && px < right() && py < bottom();
    }
    std::size_t pixel_count() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
    bool operator==(const ImageRegion&) const = default;
};

/// The whole image of `options`.
ImageRegion whole_image(const RenderOptions& options);

/// Where a window starts: x and y are multiples of this (the side of every block and tile
/// grid of the passes: mega-pixels of 4 and 8, interval tiles of 4, flag tiles of 8), so a
/// window's grids are the whole picture's.
inline constexpr int k_window_alignment = 8;

/// How far beyond a pixel the passes of `options` read to decide it (pixels): the stroke
/// reach of the blocks around it (strokes), the line pass's neighbourhood (--lines contour).
int window_margin(const RenderOptions& options);

/// The part of the image the passes draw so that every pixel of `region` (inside the image) is
/// what the whole picture has there: `region` grown by window_margin, its corners moved out to
/// multiples of k_window_alignment, clipped to the image.
ImageRegion render_window(const ImageRegion& region, const RenderOptions& options);

/// Whether the block of side `block` at (bx, by) of the block grid, or a tile of that side,
/// belongs to `region`: its top-left pixel lies in it. Every block of the image belongs to
/// exactly one region of a tiling, so the strokes and counters of blocks are kept once.
inline bool owns_cell(const ImageRegion& region, int block, int bx, int by) {
    return region.contains(block * bx, block * by);
}

/// The tiles of a width x height image cut into tile_size x tile_size regions (the last column
/// and row narrower), row by row from the top; tile_size >= 1.
std::vector<ImageRegion> tile_regions(int width, int height, int tile_size);

} // namespace hf::render
