#include "host/cpu_reference/colour_strokes.hpp"

#include <algorithm>
#include <cmath>

#include "host/render/brush.hpp"
#include "host/render/colour.hpp"
#include "host/render/pencil_colour.hpp"

namespace hf::render {

namespace {

constexpr int k_block = 8;

} // namespace

glm::dvec3 uniform_colour(const RenderOptions& options) {
    return glm::clamp(glm::dvec3(options.colour[0], options.colour[1], options.colour[2]), 0.0,
                      1.0);
}

const glm::dvec4& ColourWindow::at(glm::ivec2 pixel) const {
    const int x = std::clamp(pixel.x - window.x, 0, window.width - 1);
    const int y = std::clamp(pixel.y - window.y, 0, window.height - 1);
    return texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(window.width) +
                  static_cast<std::size_t>(x)];
}

glm::dvec3 stroke_local_colour(const ColourWindow& colours, glm::dvec2 mid, int bx, int by,
                               const glm::dvec3& fallback) {
    const glm::dvec4& at_mid = colours.at(stroke_colour_pixel(mid, colours.image_size));
    if (at_mid.a > 0.5) {
        return glm::dvec3(at_mid);
    }
    const glm::ivec2 centre = glm::clamp(glm::ivec2(k_block * bx + 4, k_block * by + 4),
                                         glm::ivec2(0), colours.image_size - 1);
    const glm::dvec4& at_centre = colours.at(centre);
    return at_centre.a > 0.5 ? glm::dvec3(at_centre) : fallback;
}

glm::dvec3 line_local_colour(const ColourWindow& colours, glm::ivec2 pixel,
                             const glm::dvec3& fallback) {
    const glm::dvec4& own = colours.at(pixel);
    if (own.a > 0.5) {
        return glm::dvec3(own);
    }
    for (int dy = -k_line_colour_reach; dy <= k_line_colour_reach; ++dy) {
        for (int dx = -k_line_colour_reach; dx <= k_line_colour_reach; ++dx) {
            const glm::ivec2 at = pixel + glm::ivec2(dx, dy);
            if (!colours.window.contains(at.x, at.y)) {
                continue;
            }
            const glm::dvec4& near = colours.at(at);
            if (near.a > 0.5) {
                return glm::dvec3(near);
            }
        }
    }
    return fallback;
}

BlockStrokes tinted_block_strokes(const MegaPixel& block, int bx, int by,
                                  const RenderOptions& options, const ColourWindow& colours) {
    BlockStrokes strokes = block_strokes(block, bx, by, options);
    for (int k = 0; k < strokes.count; ++k) {
        StrokeSegment& segment = strokes.segments[static_cast<std::size_t>(k)];
        segment.pencil =
            k_ink_shade * stroke_local_colour(colours, 0.5 * (segment.from + segment.to), bx, by,
                                              uniform_colour(options));
    }
    return strokes;
}

BlockStrokes colour_block_strokes(const MegaPixel& block, int bx, int by,
                                  const RenderOptions& options, const ColourWindow& colours) {
    RenderOptions grey = grey_pass_options(options);
    const bool brush = options.style == Style::Brush;
    if (brush) {
        grey.stroke_length *= k_brush_length;
    }
    const glm::dvec3 fallback = uniform_colour(options);
    BlockStrokes strokes = block_strokes(block, bx, by, grey);
    for (int k = 0; k < strokes.count; ++k) {
        StrokeSegment& segment = strokes.segments[static_cast<std::size_t>(k)];
        const glm::dvec3 local =
            stroke_local_colour(colours, 0.5 * (segment.from + segment.to), bx, by, fallback);
        segment.pencil = pencil_colour(local, k);
        if (brush) {
            segment.brush = brush_shape(static_cast<std::uint32_t>(bx),
                                        static_cast<std::uint32_t>(by), k, options.seed);
        }
    }
    return strokes;
}

glm::dvec3 colour_stroke_ink(int i, int j, const StrokeGrid& grid, double reach) {
    const glm::dvec2 q(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5);
    const BlockSpan span = blocks_near(grid, q, reach);
    glm::dvec3 ink(1.0);
    for (int by = span.y0; by <= span.y1; ++by) {
        for (int bx = span.x0; bx <= span.x1; ++bx) {
            const BlockStrokes& strokes = grid.at(bx, by);
            for (int k = 0; k < strokes.count; ++k) {
                const StrokeSegment& segment = strokes.segments[static_cast<std::size_t>(k)];
                double pressure = stroke_pressure(segment.grey);
                if (segment.brush) {
                    double u = 0.0;
                    if (!brush_covers(q, segment.from, segment.to, *segment.brush, u)) {
                        continue;
                    }
                    pressure = brush_pressure(*segment.brush, pressure, u);
                } else if (segment_distance(q, segment.from, segment.to) >= k_stroke_half_width) {
                    continue;
                }
                ink = glm::min(ink, stroke_rgb(segment.pencil.value_or(glm::dvec3(0.0)), pressure));
            }
        }
    }
    return ink;
}

glm::dvec3 colour_strokes_pixel(bool brush, bool hit, bool line, const glm::dvec3& ink,
                                const glm::dvec3& line_local, glm::ivec2 pixel,
                                std::uint32_t seed) {
    if (line) {
        return contour_colour(line_local);
    }
    if (!hit) {
        return glm::dvec3(1.0);
    }
    return brush ? ink : pencil_on_paper(ink, paper_tooth(pixel, seed));
}

} // namespace hf::render
