#pragma once
// Pencil strokes (docs/rendering.md, "Strokes"): the segments of each 8x8 block from its centre
// ray, and the ink they leave on a pixel. Shader counterpart: glsl/render/strokes.glsl.

#include <array>
#include <vector>

#include "host/cpu_reference/megapixels.hpp"
#include "host/render/image.hpp"
#include "host/render/render_options.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render {

/// The strokes of one block (count 0..3 from Table 1, 5 with --crosshatch).
struct BlockStrokes {
    int count = 0;
    std::array<StrokeSegment, k_max_block_strokes> segments{};
};

/// Number of strokes of a block (0..5): none without a centre hit, else Table 1's count for
/// I = 64 E_block, and 2 cross strokes more for a block of 3 with `crosshatch`.
int block_stroke_count(const MegaPixel& block, bool crosshatch);

/// The strokes of block (bx, by): block_stroke_count of them, stroke k centred on the block's
/// particle k (cross strokes 3 and 4 on particles 0 and 1) when it has one, else at the block
/// centre plus offset_k, along the block's direction (cross strokes across it),
/// `options.stroke_length` long, grey 0.75 E_block.
BlockStrokes block_strokes(const MegaPixel& block, int bx, int by, const RenderOptions& options);

/// The strokes of a rectangle of the image's block grid: blocks (first_x + x, first_y + y),
/// x < blocks_x, y < blocks_y, row-major (the whole grid, or a render window's part of it).
struct StrokeGrid {
    int first_x = 0;
    int first_y = 0;
    int blocks_x = 0;
    int blocks_y = 0;
    std::vector<BlockStrokes> blocks;

    /// The strokes of block (bx, by), which lies in the grid.
    const BlockStrokes& at(int bx, int by) const {
        return blocks[static_cast<std::size_t>(by - first_y) * static_cast<std::size_t>(blocks_x) +
                      static_cast<std::size_t>(bx - first_x)];
    }
};

/// The blocks bx in [x0, x1], by in [y0, y1] of a StrokeGrid whose centre (8 b + 4) may lie
/// within some reach of a point (empty when x1 < x0 or y1 < y0).
struct BlockSpan {
    int x0 = 0;
    int x1 = -1;
    int y0 = 0;
    int y1 = -1;
};

/// The blocks of `grid` whose centre lies within `reach` of `q` (pixels), and a few more.
BlockSpan blocks_near(const StrokeGrid& grid, glm::dvec2 q, double reach);

/// Darkest grey (0..1) of the strokes of the blocks around pixel (i, j) of the image whose
/// segment passes within 0.5 of the pixel centre; 1 (white) when none does. Blocks outside
/// `grid` count as having none: right at the image's edges, and for a window's grid right for
/// the pixels its margin was grown for (window_margin).
double stroke_ink(int i, int j, const StrokeGrid& grid, double stroke_length);

} // namespace hf::render
