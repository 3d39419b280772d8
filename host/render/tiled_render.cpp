#include "host/render/tiled_render.hpp"

#include <algorithm>
#include <stdexcept>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/cpu_reference/evaluation_choice.hpp"
#include "host/render/colour.hpp"
#include "host/render/image_region.hpp"
#include "host/render/renderer.hpp"
#include "host/render/stopwatch.hpp"

namespace hf::render {

namespace {

/// Renders one region of the picture; nullopt with `error` on failure.
using RegionRender =
    std::function<std::optional<RenderResult>(const ImageRegion& region, std::string& error)>;

/// Draws every tile with `render_region`, band by band, into `output`.
std::optional<TiledResult> draw_tiles(const RenderOptions& options, int tile_size, int channels,
                                      const TiledOutput& output, const RegionRender& render_region,
                                      TiledResult result, std::string& error) {
    result.width = options.width;
    result.height = options.height;
    if (output.keep_svg_parts) {
        result.line_ink.assign(whole_image(options).pixel_count(), 0);
    }
    const std::vector<ImageRegion> tiles = tile_regions(options.width, options.height, tile_size);
    result.tiles = static_cast<int>(tiles.size());
    std::vector<std::uint8_t> band;
    for (std::size_t first = 0; first < tiles.size();) {
        // The tiles of one band share its rows.
        const ImageRegion& left = tiles[first];
        const std::size_t row_bytes = static_cast<std::size_t>(options.width) * channels;
        band.assign(row_bytes * static_cast<std::size_t>(left.height), 0);
        std::size_t next = first;
        for (; next < tiles.size() && tiles[next].y == left.y; ++next) {
            const ImageRegion& tile = tiles[next];
            std::optional<RenderResult> part = render_region(tile, error);
            if (!part) {
                return std::nullopt;
            }
            const std::vector<std::uint8_t>& picture =
                channels == 3 ? part->colour : part->image.pixels;
            const auto tile_row = static_cast<std::ptrdiff_t>(tile.width) * channels;
            for (int row = 0; row < tile.height; ++row) {
                const auto from = picture.begin() + row * tile_row;
                std::copy(from, from + tile_row,
                          band.begin() + static_cast<std::ptrdiff_t>(row_bytes) * row +
                              static_cast<std::ptrdiff_t>(tile.x) * channels);
                if (output.keep_svg_parts) {
                    const auto ink =
                        part->line_ink.begin() + static_cast<std::ptrdiff_t>(row) * tile.width;
                    std::copy(ink, ink + tile.width,
                              result.line_ink.begin() +
                                  static_cast<std::ptrdiff_t>(tile.y + row) * options.width +
                                  tile.x);
                }
            }
            if (output.keep_svg_parts) {
                result.strokes.insert(result.strokes.end(), part->strokes.begin(),
                                      part->strokes.end());
            }
            add_region_stats(result.stats, part->stats);
        }
        if (output.keep_svg_parts && channels == 3) {
            result.picture.insert(result.picture.end(), band.begin(), band.end());
        }
        if (!output.rows(band, error)) {
            return std::nullopt;
        }
        first = next;
    }
    // A whole render lists the strokes block by block, row-major; each tile lists its own so.
    std::stable_sort(result.strokes.begin(), result.strokes.end(),
                     [](const StrokeSegment& a, const StrokeSegment& b) {
                         return a.block_y != b.block_y ? a.block_y < b.block_y
                                                       : a.block_x < b.block_x;
                     });
    return result;
}

} // namespace

int colour_channels(const CompileResult& model, Style style) {
    return model_has_colour(model) || is_colour_style(style) ? 3 : 1;
}

std::optional<TiledResult> render_tiled(const CompileResult& model, const RenderOptions& options,
                                        Backend backend, const GlChoice& gl, int tile_size,
                                        const TiledOutput& output, std::string& error) {
    if (!model.ok) {
        error = "the model did not compile";
        return std::nullopt;
    }
    if (!check_image_size(options, error)) {
        return std::nullopt;
    }
    if (tile_size < k_min_tile_size) {
        error = "the tile size " + std::to_string(tile_size) + " is too small: at least " +
                std::to_string(k_min_tile_size) + " pixels";
        return std::nullopt;
    }
    const int channels = colour_channels(model, options.style);
    if (backend == Backend::Cpu) {
        // Lowered and chosen once, not per tile.
        Clock::time_point start = Clock::now();
        CpuField field;
        try {
            field = prepare_cpu_field(model, options);
        } catch (const std::runtime_error& refused) {
            error = refused.what();
            return std::nullopt;
        }
        TiledResult result;
        result.stats.pass_ms = {{"field", milliseconds_since(start)}};
        return draw_tiles(
            options, tile_size, channels, output,
            [&](const ImageRegion& region,
                std::string& region_error) -> std::optional<RenderResult> {
                try {
                    return render_cpu(model, field, options, region);
                } catch (const std::runtime_error& failed) {
                    region_error = failed.what();
                    return std::nullopt;
                }
            },
            std::move(result), error);
    }
    std::optional<GpuSession> session = open_gpu_session(model, gl, options, error);
    if (!session) {
        return std::nullopt;
    }
    TiledResult result;
    result.stats.pass_ms = {{"context", session->context_ms}, {"shaders", session->shaders_ms}};
    result.gl = session->gl_used();
    return draw_tiles(
        options, tile_size, channels, output,
        [&](const ImageRegion& region, std::string& region_error) {
            return session->renderer->render(options, region, region_error);
        },
        std::move(result), error);
}

} // namespace hf::render
