#pragma once
// The picture's lines as pen paths for --svg (docs/rendering.md, "Output"): the pixels the line
// pass inked, thinned to their centre lines and traced as polylines.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace hf::render {

/// One pen path: a polyline in pixel coordinates (y down, pixel (i, j) has its centre at
/// (i + 0.5, j + 0.5)) and the width of the line it stands for, in pixels.
struct LinePath {
    std::vector<glm::dvec2> points;
    double width = 1;
};

/// Traces the line ink `ink` (row-major width x height, non-zero = inked) as paths that, drawn
/// with round caps and joins at their widths, cover it: the ink is thinned to 8-connected
/// centre lines (Zhang-Suen), each run between ends and junctions becomes one path (a closed
/// loop ends with its first point repeated, a lone pixel is a path of one point), every point
/// moves to the centroid of the ink around it (the centre of an even-width line lies between
/// pixels), and a path's width is the median over its points of the ink's width there (the
/// ink within a disc around the point over the disc's diameter).
std::vector<LinePath> trace_line_paths(const std::vector<std::uint8_t>& ink, int width, int height);

} // namespace hf::render
