#include "host/cpu_reference/strokes.hpp"

#include <algorithm>
#include <cmath>

#include "host/render/stroke_rules.hpp"

namespace hf::render {

namespace {

constexpr int k_block = 8;

} // namespace

int block_stroke_count(const MegaPixel& block, bool crosshatch) {
    if (!block.has_centre) {
        return 0;
    }
    int count = strokes_for_black_count(black_count(64.0 * block.e));
    return (crosshatch && count == k_max_strokes) ? k_max_block_strokes : count;
}

BlockStrokes block_strokes(const MegaPixel& block, int bx, int by, const RenderOptions& options) {
    BlockStrokes strokes;
    strokes.count = block_stroke_count(block, options.crosshatch);
    // The centre of pixel (n bx + n/2, n by + n/2), half a pixel off the block's corner-point
    // centre, so that a horizontal or vertical stroke inks one row or column, not none.
    glm::dvec2 centre(static_cast<double>(k_block * bx) + 0.5 * k_block + 0.5,
                      static_cast<double>(k_block * by) + 0.5 * k_block + 0.5);
    for (int k = 0; k < strokes.count; ++k) {
        const glm::dvec2 along = k >= k_max_strokes
                                     ? glm::dvec2(-block.direction.y, block.direction.x)
                                     : block.direction;
        const glm::dvec2 half = along * (0.5 * options.stroke_length);
        // Stroke k sits on particle k (cross strokes on particles 0 and 1) when the block owns
        // it, else at the block centre plus offset_k.
        const int particle = k < k_max_strokes ? k : k - k_max_strokes;
        const glm::dvec2 mid =
            particle < block.particle_count
                ? block.particles[static_cast<std::size_t>(particle)]
                : centre + stroke_offset(k, block.direction, static_cast<std::uint32_t>(bx),
                                         static_cast<std::uint32_t>(by), options.seed);
        StrokeSegment& segment = strokes.segments[static_cast<std::size_t>(k)];
        segment.from = mid - half;
        segment.to = mid + half;
        segment.grey = stroke_grey(block.e);
        segment.block_x = bx;
        segment.block_y = by;
    }
    return strokes;
}

BlockSpan blocks_near(const StrokeGrid& grid, glm::dvec2 q, double reach) {
    BlockSpan span;
    span.x0 = std::max(grid.first_x, static_cast<int>(std::floor((q.x - reach - 4.0) / k_block)));
    span.x1 = std::min(grid.first_x + grid.blocks_x - 1,
                       static_cast<int>(std::floor((q.x + reach - 4.0) / k_block)) + 1);
    span.y0 = std::max(grid.first_y, static_cast<int>(std::floor((q.y - reach - 4.0) / k_block)));
    span.y1 = std::min(grid.first_y + grid.blocks_y - 1,
                       static_cast<int>(std::floor((q.y + reach - 4.0) / k_block)) + 1);
    return span;
}

double stroke_ink(int i, int j, const StrokeGrid& grid, double stroke_length) {
    glm::dvec2 q(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5);
    const BlockSpan span = blocks_near(grid, q, stroke_reach(stroke_length));
    double ink = 1.0;
    for (int by = span.y0; by <= span.y1; ++by) {
        for (int bx = span.x0; bx <= span.x1; ++bx) {
            const BlockStrokes& strokes = grid.at(bx, by);
            for (int k = 0; k < strokes.count; ++k) {
                const StrokeSegment& segment = strokes.segments[static_cast<std::size_t>(k)];
                if (segment_distance(q, segment.from, segment.to) < k_stroke_half_width) {
                    ink = std::min(ink, segment.grey);
                }
            }
        }
    }
    return ink;
}

} // namespace hf::render
