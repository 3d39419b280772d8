#pragma once
// The vector form of a render (--svg), a drawing for a pen plotter: the pencil strokes as <line>
// elements and every line of the picture as <polyline> pen paths (docs/rendering.md, "Output").

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "host/render/image.hpp"

namespace hf::render {

/// An SVG document of `result` in pixel coordinates (viewBox 0 0 W H, y down): a white
/// background, with `embed_picture` (Style::Watercolour) the colour picture (result.colour) as an
/// embedded RGB PNG <image> over it (a plotter cannot draw washes; an illustrator gets the
/// picture as a layer under the pen paths), every stroke as a 1 px <line> in its grey (255 * grey
/// rounded) or its colour, in the order of result.strokes (block rows, top to bottom), then the
/// line ink (result.line_ink) as <polyline> pen paths with round caps and joins at their widths
/// (trace_line_paths), in order_paths' nearest-endpoint order: black, or for a picture in colour
/// the mean colour of the picture's line pixels under the path's points (path_colour).
std::string render_svg(const RenderResult& result, bool embed_picture = false);

/// The same document made from its parts: a width x height picture's strokes and line ink
/// (row-major, non-zero = inked), as a tiled render keeps them (tiled_render.hpp), and the
/// picture in colour (RGB, 3 bytes a pixel, row-major; empty for a grey picture: black paths, the
/// grey styles' document), embedded with `embed_picture`.
std::string render_svg(int width, int height, const std::vector<StrokeSegment>& strokes,
                       const std::vector<std::uint8_t>& line_ink,
                       std::span<const std::uint8_t> picture = {}, bool embed_picture = false);

} // namespace hf::render
