#pragma once
// Pictures of any size in bounded memory (docs/rendering.md, "Posters"): the image is drawn
// tile by tile, each tile with the margin its passes read (image_region.hpp), and handed on
// band by band, so memory follows the tile size and the picture's width, not its area. Every
// pixel is what a render of the whole image gives.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hf2glsl/compile.hpp"
#include "host/render/image.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Side of the tiles of render_tiled by default, in pixels: images up to this size are drawn
/// in one piece, and a tile's render targets (about 160 bytes a pixel) stay near 200 MB.
inline constexpr int k_default_tile_size = 1024;
/// Smallest tile side render_tiled takes.
inline constexpr int k_min_tile_size = 16;

/// The channels of `model`'s pictures in `style`: 3 (RGB) for a model in colour (colour.hpp) or
/// a colour style, else 1.
int colour_channels(const CompileResult& model, Style style);

/// What render_tiled hands on and keeps of the picture.
struct TiledOutput {
    /// Gets the picture's rows in order from the top, a band of whole rows at a time: width
    /// bytes each, or for a model in colour (colour_channels) 3 width, R G B per pixel;
    /// returning false with an error stops the render.
    std::function<bool(std::span<const std::uint8_t> rows, std::string& error)> rows;
    /// Also keep the strokes and the line ink of the whole picture (for --svg): 1 byte a pixel;
    /// for a picture in colour also its RGB (the pen paths' colours; watercolour's SVG embeds
    /// it): 3 bytes a pixel more.
    bool keep_svg_parts = false;
};

/// A tiled render: its counters (the whole picture's, add_region_stats), the GL it ran on, and
/// with keep_svg_parts the picture's strokes (in the order a whole render lists them), line
/// ink (RenderResult::line_ink) and, in watercolour, its RGB.
struct TiledResult {
    int width = 0;
    int height = 0;
    int tiles = 0;
    RenderStats stats;
    GlUsed gl;
    std::vector<StrokeSegment> strokes;
    std::vector<std::uint8_t> line_ink;
    /// With keep_svg_parts for a picture in colour: its RGB rows (render_svg's picture).
    std::vector<std::uint8_t> picture;
};

/// Renders `model` (a successful compile) with `options` in tile_size x tile_size tiles
/// (tile_regions), as render_model does but handing the picture on through `output` instead of
/// holding it: Backend::Gpu makes one headless context of `gl` and one GpuRenderer for all
/// tiles; Backend::Cpu renders each tile with render_cpu. Returns nullopt and sets `error` to a
/// plain sentence as render_model does, when tile_size is below k_min_tile_size, or when
/// `output.rows` fails.
std::optional<TiledResult> render_tiled(const CompileResult& model, const RenderOptions& options,
                                        Backend backend, const GlChoice& gl, int tile_size,
                                        const TiledOutput& output, std::string& error);

} // namespace hf::render
