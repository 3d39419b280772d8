#include "host/render/image_region.hpp"

#include <algorithm>
#include <cmath>

#include "host/cpu_reference/megapixels.hpp"
#include "host/render/brush.hpp"
#include "host/render/stroke_rules.hpp"
#include "host/render/watercolour.hpp"

namespace hf::render {

ImageRegion whole_image(const RenderOptions& options) {
    return ImageRegion{0, 0, options.width, options.height};
}

int window_margin(const RenderOptions& options) {
    int margin = 0;
    if (options.lines == Lines::Contour) {
        // is_line_pixel reads the flags within ceil(w + 0.5), each made from its 4-neighbours.
        margin = static_cast<int>(std::ceil(options.line_width + 0.5)) + 1;
    }
    if (draws_strokes(options.style)) {
        // A pixel's ink comes from the blocks whose centre lies within the stroke reach; such a
        // block reaches half a block further, and the window must hold its top-left pixel. The
        // brush's strokes are longer and wider.
        const double block_reach = style_stroke_reach(options.style, options.stroke_length) +
                                   0.5 * megapixel_size(options.style) + 1.0;
        margin = std::max(margin, static_cast<int>(std::ceil(block_reach)));
    }
    if (options.style == Style::Watercolour) {
        // A pixel's wash reads the surface colours and greys within k_wash_radius for its edges.
        margin = std::max(margin, k_wash_radius);
    }
    return margin;
}

ImageRegion render_window(const ImageRegion& region, const RenderOptions& options) {
    const int margin = window_margin(options);
    // Both ends aligned: a block's centre ray starts where the tile pass bounded that point,
    // and the tile of a block's centre (8 bx + 4) lies in the window only when the window ends
    // on a block boundary or at the image's edge (where the whole picture clamps alike).
    auto align_down = [](int v) { return v - v % k_window_alignment; };
    auto align_up = [](int v) {
        return v + (k_window_alignment - v % k_window_alignment) % k_window_alignment;
    };
    const int x0 = align_down(std::max(region.x - margin, 0));
    const int y0 = align_down(std::max(region.y - margin, 0));
    const int x1 = std::min(align_up(region.right() + margin), options.width);
    const int y1 = std::min(align_up(region.bottom() + margin), options.height);
    return ImageRegion{x0, y0, x1 - x0, y1 - y0};
}

std::vector<ImageRegion> tile_regions(int width, int height, int tile_size) {
    std::vector<ImageRegion> tiles;
    for (int y = 0; y < height; y += tile_size) {
        for (int x = 0; x < width; x += tile_size) {
            tiles.push_back(
                ImageRegion{x, y, std::min(tile_size, width - x), std::min(tile_size, height - y)});
        }
    }
    return tiles;
}

} // namespace hf::render
