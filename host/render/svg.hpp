#pragma once
// The vector form of a render (--svg): the pencil strokes as <line> elements and the silhouette
// outline as closed <polyline> elements (docs/rendering.md, "Output").

#include <string>

#include "host/render/image.hpp"

namespace hf::render {

/// An SVG document of `result` in pixel coordinates (viewBox 0 0 W H, y down): a white
/// background, every stroke as a 1 px <line> in its grey (255 * grey rounded), every outline as
/// a black 1 px <polyline>.
std::string render_svg(const RenderResult& result);

} // namespace hf::render
