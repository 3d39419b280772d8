#pragma once
// The vector form of a render (--svg), a drawing for a pen plotter: the pencil strokes as <line>
// elements and every line of the picture as <polyline> pen paths (docs/rendering.md, "Output").

#include <cstdint>
#include <string>
#include <vector>

#include "host/render/image.hpp"

namespace hf::render {

/// An SVG document of `result` in pixel coordinates (viewBox 0 0 W H, y down): a white
/// background, every stroke as a 1 px <line> in its grey (255 * grey rounded), in the order of
/// result.strokes (block rows, top to bottom), then the line ink (result.line_ink) as black
/// <polyline> pen paths with round caps and joins at their widths (trace_line_paths), in
/// order_paths' nearest-endpoint order.
std::string render_svg(const RenderResult& result);

/// The same document made from its parts: a width x height picture's strokes and line ink
/// (row-major, non-zero = inked), as a tiled render keeps them (tiled_render.hpp).
std::string render_svg(int width, int height, const std::vector<StrokeSegment>& strokes,
                       const std::vector<std::uint8_t>& line_ink);

} // namespace hf::render
