#include "host/cpu_reference/cpu_renderer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "hf2glsl/evaluator.hpp"
#include "host/cpu_reference/colour_strokes.hpp"
#include "host/cpu_reference/edges.hpp"
#include "host/cpu_reference/evaluation_choice.hpp"
#include "host/cpu_reference/megapixels.hpp"
#include "host/cpu_reference/outline.hpp"
#include "host/cpu_reference/parallel_rows.hpp"
#include "host/cpu_reference/shading.hpp"
#include "host/cpu_reference/strokes.hpp"
#include "host/cpu_reference/styles.hpp"
#include "host/cpu_reference/tile_focus.hpp"
#include "host/render/brush.hpp"
#include "host/render/colour.hpp"
#include "host/render/stopwatch.hpp"
#include "host/render/watercolour.hpp"

namespace hf::render {

namespace {

std::size_t index_of(int x, int y, int width) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
}

/// What one ray or tile cost. Kept item by item, so that a region counts the items it owns
/// and the regions of a tiling count every item once.
struct Cost {
    /// The ray's field evaluations along its march (its "steps"; 0 for a tile).
    int steps = 0;
    /// Evaluations at points (the march and the gradient) and over boxes.
    long long points = 0;
    long long intervals = 0;
};

EvaluationCounts counts_of(const hf::Evaluator& f) {
    return EvaluationCounts{f.evaluation_count(), f.interval_count()};
}

/// The cost of what `f` evaluated since `before`, with `steps` steps.
Cost cost_since(const hf::Evaluator& f, const EvaluationCounts& before, int steps) {
    return Cost{steps, f.evaluation_count() - before.points, f.interval_count() - before.intervals};
}

/// The costs of the items a region owns. Each pass tallies row by row and adds the rows up in
/// order, so the stats do not depend on the threads.
struct Tally {
    long long rays = 0;
    long long total_steps = 0;
    long long max_steps = 0;
    long long points = 0;
    long long intervals = 0;

    void add(const Cost& cost) {
        points += cost.points;
        intervals += cost.intervals;
    }
    void add_ray(const Cost& cost) {
        ++rays;
        total_steps += cost.steps;
        max_steps = std::max(max_steps, static_cast<long long>(cost.steps));
        add(cost);
    }
    void add_rows(const std::vector<Tally>& rows) {
        for (const Tally& row : rows) {
            rays += row.rays;
            total_steps += row.total_steps;
            max_steps = std::max(max_steps, row.max_steps);
            points += row.points;
            intervals += row.intervals;
        }
    }
};

/// The window's part of the block grid of a render: n x n blocks (first_x + x, first_y + y),
/// x < blocks_x, y < blocks_y, row-major.
struct BlockGrid {
    int n = 8;
    int first_x = 0;
    int first_y = 0;
    int blocks_x = 0;
    int blocks_y = 0;
    std::vector<MegaPixel> blocks; ///< empty when the style does not use them

    const MegaPixel& at_pixel(int i, int j) const {
        return blocks[index_of(i / n - first_x, j / n - first_y, blocks_x)];
    }
};

/// The window's part of the tile bounds of the interval marching: tiles (first_x + x,
/// first_y + y), x < tiles_x, y < tiles_y, row-major, of the whole image's image_tiles_x x
/// image_tiles_y; empty for the other methods (rays then start at t0).
struct TileGrid {
    int first_x = 0;
    int first_y = 0;
    int tiles_x = 0;
    int tiles_y = 0;
    int image_tiles_x = 0;
    int image_tiles_y = 0;
    std::vector<TileBound> tiles;

    /// The bound of the tile holding image point (px, py); nullptr without tiles.
    const TileBound* at(double px, double py) const {
        if (tiles.empty()) {
            return nullptr;
        }
        // Clamped to the whole image's grid, as the whole render does (the centre of a partial
        // block may lie beyond the image), then found in the window's part, which tile_pass
        // makes large enough (the clamp there only keeps a bug from reading outside it).
        const int tx =
            std::clamp(static_cast<int>(std::floor(px / k_tile_size)), 0, image_tiles_x - 1) -
            first_x;
        const int ty =
            std::clamp(static_cast<int>(std::floor(py / k_tile_size)), 0, image_tiles_y - 1) -
            first_y;
        assert(tx >= 0 && ty >= 0 && tx < tiles_x && ty < tiles_y);
        return &tiles[index_of(std::clamp(tx, 0, tiles_x - 1), std::clamp(ty, 0, tiles_y - 1),
                               tiles_x)];
    }
};

/// Pass "tiles" (interval marching only): the bound of every k_tile_size x k_tile_size tile
/// that a pixel of `window` or the centre of one of its blocks lies in; tallies the tiles that
/// `region` owns.
TileGrid tile_pass(const RenderSetup& setup, const ImageRegion& window, const ImageRegion& region,
                   const hf::Evaluator& prototype, const TileFocus& focus, int threads,
                   RenderStats& stats, Tally& tally) {
    TileGrid grid;
    if (setup.march_.marching != Marching::Interval) {
        return grid;
    }
    Clock::time_point start = Clock::now();
    const RenderOptions& options = setup.options_;
    const int n = megapixel_size(options.style);
    // The centre of the window's last, partial block may lie beyond the window.
    const bool blocks = uses_megapixels(options.style);
    const int right = blocks ? n * megapixel_count(window.right(), n) : window.right();
    const int bottom = blocks ? n * megapixel_count(window.bottom(), n) : window.bottom();
    grid.image_tiles_x = megapixel_count(options.width, k_tile_size);
    grid.image_tiles_y = megapixel_count(options.height, k_tile_size);
    grid.first_x = window.x / k_tile_size;
    grid.first_y = window.y / k_tile_size;
    grid.tiles_x = std::min(megapixel_count(right, k_tile_size), grid.image_tiles_x) - grid.first_x;
    grid.tiles_y =
        std::min(megapixel_count(bottom, k_tile_size), grid.image_tiles_y) - grid.first_y;
    grid.tiles.resize(index_of(0, grid.tiles_y, grid.tiles_x));
    std::vector<Tally> rows(static_cast<std::size_t>(grid.tiles_y));
    parallel_rows(grid.tiles_y, threads, prototype, [&](hf::Evaluator& f, int y) {
        const int ty = grid.first_y + y;
        for (int x = 0; x < grid.tiles_x; ++x) {
            const int tx = grid.first_x + x;
            const EvaluationCounts before = counts_of(f);
            focus.focus(f, k_tile_size * (tx + 0.5), k_tile_size * (ty + 0.5));
            grid.tiles[index_of(x, y, grid.tiles_x)] =
                tile_bound(f, setup.camera_, setup.march_, tx, ty);
            if (owns_cell(region, k_tile_size, tx, ty)) {
                rows[static_cast<std::size_t>(y)].add(cost_since(f, before, 0));
            }
        }
    });
    tally.add_rows(rows);
    stats.pass_ms.emplace_back("tiles", milliseconds_since(start));
    return grid;
}

/// Pass "megapixels": the centre ray of every block that `window` touches (styles that use
/// blocks only); tallies the blocks that `region` owns.
BlockGrid megapixel_pass(const RenderSetup& setup, const ImageRegion& window,
                         const ImageRegion& region, const hf::Evaluator& prototype,
                         const TileFocus& focus, int threads, const TileGrid& tiles,
                         RenderStats& stats, Tally& tally) {
    const RenderOptions& options = setup.options_;
    BlockGrid grid;
    grid.n = megapixel_size(options.style);
    grid.first_x = window.x / grid.n;
    grid.first_y = window.y / grid.n;
    grid.blocks_x = megapixel_count(window.right(), grid.n) - grid.first_x;
    grid.blocks_y = megapixel_count(window.bottom(), grid.n) - grid.first_y;
    if (!uses_megapixels(options.style)) {
        return grid;
    }
    Clock::time_point start = Clock::now();
    grid.blocks.resize(index_of(0, grid.blocks_y, grid.blocks_x));
    std::vector<Tally> rows(static_cast<std::size_t>(grid.blocks_y));
    const double half = 0.5 * static_cast<double>(grid.n);
    parallel_rows(grid.blocks_y, threads, prototype, [&](hf::Evaluator& f, int y) {
        const int by = grid.first_y + y;
        for (int x = 0; x < grid.blocks_x; ++x) {
            const int bx = grid.first_x + x;
            const EvaluationCounts before = counts_of(f);
            const std::size_t k = index_of(x, y, grid.blocks_x);
            const double cx = static_cast<double>(grid.n * bx) + half;
            const double cy = static_cast<double>(grid.n * by) + half;
            focus.focus(f, cx, cy);
            grid.blocks[k] = shade_megapixel(f, setup, grid.n, bx, by, tiles.at(cx, cy));
            if (owns_cell(region, grid.n, bx, by)) {
                rows[static_cast<std::size_t>(y)].add_ray(
                    cost_since(f, before, grid.blocks[k].steps));
            }
        }
    });
    tally.add_rows(rows);
    stats.pass_ms.emplace_back("megapixels", milliseconds_since(start));
    return grid;
}

/// What the pixel pass found at the pixels of a window (row-major, window.width x
/// window.height): grey in the style, hit, line ink and the surfel (what the GPU's surface
/// target holds).
struct WindowPixels {
    std::vector<std::uint8_t> grey;
    std::vector<std::uint8_t> hit;
    std::vector<std::uint8_t> ink;
    std::vector<Surfel> surfels;
};

/// Pass "pixels": every pixel's own ray over `window`; tallies the rays of `region`'s pixels.
WindowPixels pixel_pass(const RenderSetup& setup, const ImageRegion& window,
                        const ImageRegion& region, const hf::Evaluator& prototype,
                        const TileFocus& focus, int threads, const TileGrid& tiles,
                        const BlockGrid& grid, RenderStats& stats, Tally& tally) {
    Clock::time_point start = Clock::now();
    WindowPixels pixels;
    const std::size_t count = window.pixel_count();
    pixels.grey.assign(count, k_white);
    pixels.hit.assign(count, 0);
    pixels.ink.assign(count, 0);
    pixels.surfels.assign(count, Surfel{});
    std::vector<Tally> rows(static_cast<std::size_t>(window.height));
    const bool inks_lines = setup.options_.style != Style::Shaded;
    const bool contour = setup.options_.lines == Lines::Contour;
    const MegaPixel no_block;
    parallel_rows(window.height, threads, prototype, [&](hf::Evaluator& f, int y) {
        const int j = window.y + y;
        for (int x = 0; x < window.width; ++x) {
            const int i = window.x + x;
            const double px = static_cast<double>(i) + 0.5;
            const double py = static_cast<double>(j) + 0.5;
            const EvaluationCounts before = counts_of(f);
            focus.focus(f, px, py);
            RaySample pixel = trace_ray(f, setup, px, py, tiles.at(px, py));
            const std::size_t k = index_of(x, y, window.width);
            if (region.contains(i, j)) {
                rows[static_cast<std::size_t>(y)].add_ray(cost_since(f, before, pixel.steps));
            }
            if (pixel.hit) {
                pixels.surfels[k] = make_surfel(setup.camera_, i, j, pixel.n, pixel.t);
            }
            if (contour) {
                pixel.silhouette = false;
            }
            const MegaPixel& block = grid.blocks.empty() ? no_block : grid.at_pixel(i, j);
            pixels.grey[k] = pixel_grey(setup, pixel, block, i, j);
            pixels.hit[k] = pixel.hit ? 1 : 0;
            pixels.ink[k] = pixel.hit && pixel.silhouette && inks_lines ? 1 : 0;
        }
    });
    tally.add_rows(rows);
    stats.pass_ms.emplace_back("pixels", milliseconds_since(start));
    return pixels;
}

/// Pass "lines" (--lines contour): the line mask from the window's surfels, drawn black in
/// every style but shaded (the GPU does this in its composite pass).
void line_pass(const RenderSetup& setup, const ImageRegion& window, WindowPixels& pixels,
               RenderStats& stats) {
    Clock::time_point start = Clock::now();
    const RenderOptions& options = setup.options_;
    const std::vector<std::uint8_t> mask =
        line_mask(pixels.surfels, window.width, window.height, options);
    if (options.style != Style::Shaded) {
        for (std::size_t k = 0; k < mask.size(); ++k) {
            if (mask[k] != 0) {
                pixels.grey[k] = k_black;
                pixels.ink[k] = 1;
            }
        }
    }
    stats.pass_ms.emplace_back("lines", milliseconds_since(start));
}

/// The values of `window_values` (row-major over `window`) at the pixels of `region`, which
/// lies inside the window.
template <class T>
std::vector<T> crop(std::vector<T>&& window_values, const ImageRegion& window,
                    const ImageRegion& region) {
    if (window == region) {
        return std::move(window_values);
    }
    std::vector<T> values;
    values.reserve(region.pixel_count());
    for (int j = region.y; j < region.bottom(); ++j) {
        const auto row =
            window_values.begin() +
            static_cast<std::ptrdiff_t>(index_of(region.x - window.x, j - window.y, window.width));
        values.insert(values.end(), row, row + region.width);
    }
    return values;
}

/// The strokes `make(block, bx, by)` of each block of the window's grid; those of the blocks
/// `region` owns are appended to `owned`, in block order.
template <class Make>
StrokeGrid window_strokes(const BlockGrid& grid, const ImageRegion& region,
                          std::vector<StrokeSegment>& owned, Make&& make) {
    StrokeGrid strokes{grid.first_x, grid.first_y, grid.blocks_x, grid.blocks_y,
                       std::vector<BlockStrokes>(grid.blocks.size())};
    for (int y = 0; y < grid.blocks_y; ++y) {
        const int by = grid.first_y + y;
        for (int x = 0; x < grid.blocks_x; ++x) {
            const int bx = grid.first_x + x;
            const std::size_t k = index_of(x, y, grid.blocks_x);
            BlockStrokes& block = strokes.blocks[k];
            block = make(grid.blocks[k], bx, by);
            if (owns_cell(region, grid.n, bx, by)) {
                owned.insert(owned.end(), block.segments.begin(),
                             block.segments.begin() + block.count);
            }
        }
    }
    return strokes;
}

/// Pass "strokes": the segments of each block of the window (result.strokes keeps those of the
/// blocks `region` owns, in block order), then their ink on every pixel of the region that is
/// not background.
/// With `tint` (a model in colour) the kept strokes carry the colour their ink is drawn in
/// (tinted_block_strokes), for --svg.
void stroke_pass(const RenderSetup& setup, const ImageRegion& region,
                 const hf::Evaluator& prototype, int threads, const BlockGrid& grid,
                 const ColourWindow* tint, RenderResult& result) {
    Clock::time_point start = Clock::now();
    const RenderOptions& options = setup.options_;
    const StrokeGrid strokes =
        window_strokes(grid, region, result.strokes, [&](const MegaPixel& block, int bx, int by) {
            return tint != nullptr ? tinted_block_strokes(block, bx, by, options, *tint)
                                   : block_strokes(block, bx, by, options);
        });
    parallel_rows(region.height, threads, prototype, [&](hf::Evaluator&, int y) {
        for (int x = 0; x < region.width; ++x) {
            const std::size_t k = index_of(x, y, region.width);
            if (result.hit_mask[k] == 0) {
                continue;
            }
            std::uint8_t& grey = result.image.pixels[k];
            grey = std::min(grey, grey_byte(stroke_ink(region.x + x, region.y + y, strokes,
                                                       options.stroke_length)));
        }
    });
    result.stats.pass_ms.emplace_back("strokes", milliseconds_since(start));
}

/// The colour of the surface every pixel of the window shows, for a picture in colour (the
/// surface colour pass of glsl/render/surface_colour.frag).
struct WindowColours {
    std::vector<glm::dvec3> rgb; ///< 0 on a miss
    std::vector<std::uint8_t> hit;
};

/// Pass "surface colour": every hit pixel's surface colour over `window`, from s (the model's
/// attributes at the hit point) or options.colour for a model without s.
WindowColours surface_colour_pass(const RenderOptions& options, bool model_colours,
                                  const ImageRegion& window, const WindowPixels& pixels,
                                  const hf::Evaluator& prototype, int threads, RenderStats& stats) {
    Clock::time_point start = Clock::now();
    WindowColours colours;
    colours.rgb.assign(window.pixel_count(), glm::dvec3(0.0));
    colours.hit = pixels.hit;
    const glm::dvec3 uniform =
        glm::clamp(glm::dvec3(options.colour[0], options.colour[1], options.colour[2]), 0.0, 1.0);
    parallel_rows(window.height, threads, prototype, [&](hf::Evaluator& f, int y) {
        for (int x = 0; x < window.width; ++x) {
            const std::size_t k = index_of(x, y, window.width);
            if (pixels.hit[k] == 0) {
                continue;
            }
            if (model_colours) {
                f.value(pixels.surfels[k].p);
                colours.rgb[k] = surface_colour(f.attributes());
            } else {
                colours.rgb[k] = uniform;
            }
        }
    });
    stats.pass_ms.emplace_back("surface colour", milliseconds_since(start));
    return colours;
}

/// Style::Watercolour (host/render/watercolour.hpp): the RGB of window pixel (x, y): paper where
/// it shows no surface, else its wash, from the surface colours and greys of the window around
/// it (glsl/render/watercolour.glsl's watercolour_texel).
glm::dvec3 watercolour_at(const RenderSetup& setup, const ImageRegion& window,
                          const WindowColours& colours, const WindowPixels& pixels, int x, int y) {
    const int i = window.x + x;
    const int j = window.y + y;
    const std::uint32_t seed = setup.options_.seed;
    const std::size_t at = index_of(x, y, window.width);
    if (colours.hit[at] == 0) {
        return paper_colour(paper_texture(i, j, seed));
    }
    auto texel = [&](std::size_t k) {
        return WashTexel{glm::dvec4(colours.rgb[k], colours.hit[k] != 0 ? 1.0 : 0.0),
                         pixels.grey[k] / 255.0};
    };
    const WashTexel centre = texel(at);
    WashPixel pixel;
    pixel.light = centre.light;
    pixel.colour = colours.rgb[at];
    pixel.p = pixels.surfels[at].p;
    pixel.i = i;
    pixel.j = j;
    pixel.boundary =
        wash_boundary_distances(centre, [&](int dx, int dy) -> std::optional<WashTexel> {
            const int qx = x + dx;
            const int qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= window.width || qy >= window.height) {
                return std::nullopt;
            }
            return texel(index_of(qx, qy, window.width));
        });
    return watercolour_pixel(pixel, wash_unit(setup.camera_, setup.options_.zoom),
                             setup.camera_.diagonal_, seed);
}

/// Pass "colour", for a picture in colour (host/render/colour.hpp): each pixel of the region in
/// RGB, from its grey and the colour of the surface it shows (for Style::Watercolour its wash,
/// which reads the surface colours around it).
void colour_pass(const RenderSetup& setup, const RenderOptions& options, const ImageRegion& window,
                 const ImageRegion& region, const WindowColours& colours,
                 const WindowPixels& pixels, RenderResult& result) {
    Clock::time_point start = Clock::now();
    result.colour.assign(3 * region.pixel_count(), 0);
    for (int y = 0; y < region.height; ++y) {
        for (int x = 0; x < region.width; ++x) {
            const std::size_t k = index_of(x, y, region.width);
            const std::size_t at =
                index_of(region.x + x - window.x, region.y + y - window.y, window.width);
            const int grey = result.image.pixels[k];
            const glm::dvec3 rgb =
                options.style == Style::Watercolour
                    ? watercolour_at(setup, window, colours, pixels, region.x + x - window.x,
                                     region.y + y - window.y)
                : colours.hit[at] != 0 ? pixel_colour(options.style, grey, colours.rgb[at])
                                       : glm::dvec3(grey / 255.0);
            for (int c = 0; c < 3; ++c) {
                result.colour[3 * k + static_cast<std::size_t>(c)] = colour_byte(rgb[c]);
            }
        }
    }
    result.stats.pass_ms.emplace_back("colour", milliseconds_since(start));
}

/// The window's surface colours in the GPU target's form (RGB, a = hit).
ColourWindow colour_window(const RenderOptions& options, const ImageRegion& window,
                           const WindowColours& colours) {
    ColourWindow surface{window, glm::ivec2(options.width, options.height), {}};
    surface.texels.reserve(colours.rgb.size());
    for (std::size_t k = 0; k < colours.rgb.size(); ++k) {
        surface.texels.emplace_back(colours.rgb[k], colours.hit[k] != 0 ? 1.0 : 0.0);
    }
    return surface;
}

/// Pass "colour strokes", for a colour stroke style (colour_strokes.hpp): the colour strokes of
/// each block of the window (they replace result.strokes of the blocks `region` owns), then
/// their ink on every pixel of the region that is not background (1 elsewhere).
std::vector<glm::dvec3> colour_stroke_pass(const RenderOptions& options, const ImageRegion& window,
                                           const ImageRegion& region,
                                           const hf::Evaluator& prototype, int threads,
                                           const BlockGrid& grid, const WindowColours& colours,
                                           RenderResult& result) {
    Clock::time_point start = Clock::now();
    const ColourWindow surface = colour_window(options, window, colours);
    result.strokes.clear();
    const StrokeGrid strokes =
        window_strokes(grid, region, result.strokes, [&](const MegaPixel& block, int bx, int by) {
            return colour_block_strokes(block, bx, by, options, surface);
        });
    const double reach = style_stroke_reach(options.style, options.stroke_length);
    std::vector<glm::dvec3> ink(region.pixel_count(), glm::dvec3(1.0));
    parallel_rows(region.height, threads, prototype, [&](hf::Evaluator&, int y) {
        for (int x = 0; x < region.width; ++x) {
            const std::size_t k = index_of(x, y, region.width);
            if (result.hit_mask[k] != 0) {
                ink[k] = colour_stroke_ink(region.x + x, region.y + y, strokes, reach);
            }
        }
    });
    result.stats.pass_ms.emplace_back("colour strokes", milliseconds_since(start));
    return ink;
}

/// Pass "colour" of a colour stroke style (colour_strokes_pixel): each pixel of the region in
/// RGB from the colour strokes' ink, the line ink and the surface colours.
void colour_strokes_colour_pass(const RenderOptions& options, const ImageRegion& window,
                                const ImageRegion& region, const WindowColours& colours,
                                const std::vector<glm::dvec3>& ink, RenderResult& result) {
    Clock::time_point start = Clock::now();
    const ColourWindow surface = colour_window(options, window, colours);
    const glm::dvec3 fallback = uniform_colour(options);
    result.colour.assign(3 * region.pixel_count(), 0);
    for (int y = 0; y < region.height; ++y) {
        for (int x = 0; x < region.width; ++x) {
            const std::size_t k = index_of(x, y, region.width);
            const glm::ivec2 pixel(region.x + x, region.y + y);
            const bool line = result.line_ink[k] != 0;
            const glm::dvec3 rgb = colour_strokes_pixel(
                options.style == Style::Brush, result.hit_mask[k] != 0, line, ink[k],
                line ? line_local_colour(surface, pixel, fallback) : glm::dvec3(0.0), pixel,
                options.seed);
            for (int c = 0; c < 3; ++c) {
                result.colour[3 * k + static_cast<std::size_t>(c)] = colour_byte(rgb[c]);
            }
        }
    }
    result.stats.pass_ms.emplace_back("colour", milliseconds_since(start));
}

/// The evaluator the passes copy: on `field`'s tape, else walking the tree; with the tape and a
/// marching that reads only signs, `focus` gets the window's tile tapes ("tapes" pass).
hf::Evaluator cpu_evaluator(const CompileResult& model, const CpuField& field,
                            const RenderOptions& options, const RenderSetup& setup,
                            const ImageRegion& window, int threads, TileFocus& focus,
                            RenderStats& stats) {
    hf::Evaluator evaluator(model.program, options.params);
    stats.evaluation = "tree";
    if (field.evaluation != Evaluation::Tape) {
        return evaluator;
    }
    if (!field.tape) {
        throw std::invalid_argument("render_cpu: a tape field without its tape");
    }
    Clock::time_point start = Clock::now();
    evaluator.use_tape(field.tape);
    stats.evaluation = "tape";
    stats.tape_instructions = static_cast<long long>(field.tape->instructions.size());
    if (setup.march_.marching != Marching::Lipschitz) {
        focus = TileFocus(*field.tape, setup.camera_, window, resolve_thread_count(threads));
        stats.tile_tape_instructions = focus.instructions_over_tiles();
        stats.tape_tiles = focus.tile_count();
    }
    stats.pass_ms.emplace_back("tapes", milliseconds_since(start));
    return evaluator;
}

/// Writes the tally of a region's rays, blocks and tiles into its counters.
void write_counts(const Tally& tally, RenderStats& stats) {
    stats.rays = tally.rays;
    stats.total_steps = tally.total_steps;
    stats.max_steps = tally.max_steps;
    stats.mean_steps =
        tally.rays > 0 ? static_cast<double>(tally.total_steps) / static_cast<double>(tally.rays)
                       : 0.0;
    stats.field_evaluations = tally.points;
    stats.interval_evaluations = tally.intervals;
}

} // namespace

RenderResult render_cpu(const CompileResult& model, const RenderOptions& options, int threads) {
    return render_cpu(model, options, whole_image(options), threads);
}

RenderResult render_cpu(const CompileResult& model, const RenderOptions& options,
                        const ImageRegion& region, int threads) {
    if (!model.ok || !model.program) {
        throw std::invalid_argument("render_cpu needs a successful compile");
    }
    return render_cpu(model, prepare_cpu_field(model, options), options, region, threads);
}

RenderResult render_cpu(const CompileResult& model, const CpuField& field,
                        const RenderOptions& picture_options, const ImageRegion& region,
                        int threads) {
    // Every pass but the colour pass draws the grey picture of the style's grey style.
    const RenderOptions options = grey_pass_options(picture_options);
    if (!model.ok || !model.program) {
        throw std::invalid_argument("render_cpu needs a successful compile");
    }
    if (options.width <= 0 || options.height <= 0) {
        throw std::invalid_argument("render_cpu needs a positive image size");
    }
    if (region.width <= 0 || region.height <= 0 || region.x < 0 || region.y < 0 ||
        region.right() > options.width || region.bottom() > options.height) {
        throw std::invalid_argument("render_cpu needs a region that is not empty and lies "
                                    "inside the image");
    }
    const RenderSetup setup(options);
    // The window of the picture's own style (the brush reaches further than the pencil,
    // watercolour reads around its pixels).
    const ImageRegion window = render_window(region, picture_options);
    RenderResult result;
    Tally tally;
    TileFocus focus;
    const hf::Evaluator prototype =
        cpu_evaluator(model, field, options, setup, window, threads, focus, result.stats);

    const TileGrid tiles =
        tile_pass(setup, window, region, prototype, focus, threads, result.stats, tally);
    const BlockGrid grid = megapixel_pass(setup, window, region, prototype, focus, threads, tiles,
                                          result.stats, tally);
    WindowPixels pixels = pixel_pass(setup, window, region, prototype, focus, threads, tiles, grid,
                                     result.stats, tally);
    const bool in_colour = model_has_colour(model) || is_colour_style(picture_options.style);
    WindowColours colours;
    if (in_colour) {
        colours = surface_colour_pass(picture_options, model_has_colour(model), window, pixels,
                                      prototype, threads, result.stats);
    }
    if (options.lines == Lines::Contour) {
        line_pass(setup, window, pixels, result.stats);
    }
    write_counts(tally, result.stats);
    result.image.width = region.width;
    result.image.height = region.height;
    // A copy: the colour pass of watercolour reads the window's grey.
    result.image.pixels = crop(std::vector<std::uint8_t>(pixels.grey), window, region);
    result.hit_mask = crop(std::move(pixels.hit), window, region);
    result.line_ink = crop(std::move(pixels.ink), window, region);
    result.hit_t.reserve(region.pixel_count());
    for (int j = region.y; j < region.bottom(); ++j) {
        for (int i = region.x; i < region.right(); ++i) {
            result.hit_t.push_back(static_cast<float>(
                pixels.surfels[index_of(i - window.x, j - window.y, window.width)].t));
        }
    }
    result.stats.pixels = static_cast<long long>(region.pixel_count());
    result.stats.hits = std::count(result.hit_mask.begin(), result.hit_mask.end(), std::uint8_t{1});
    if (options.style == Style::Strokes) {
        std::optional<ColourWindow> tint;
        if (in_colour && !draws_colour_strokes(picture_options.style)) {
            tint = colour_window(picture_options, window, colours);
        }
        stroke_pass(setup, region, prototype, threads, grid, tint ? &*tint : nullptr, result);
    }
    if (draws_colour_strokes(picture_options.style)) {
        const std::vector<glm::dvec3> ink = colour_stroke_pass(
            picture_options, window, region, prototype, threads, grid, colours, result);
        colour_strokes_colour_pass(picture_options, window, region, colours, ink, result);
    } else if (in_colour) {
        colour_pass(setup, picture_options, window, region, colours, pixels, result);
    }

    // Pass "outlines": the boundary of the region's hit mask (RenderResult::outlines).
    Clock::time_point start = Clock::now();
    result.outlines = trace_outlines(result.hit_mask, region.width, region.height);
    const glm::dvec2 corner(static_cast<double>(region.x), static_cast<double>(region.y));
    for (std::vector<glm::dvec2>& outline : result.outlines) {
        for (glm::dvec2& point : outline) {
            point += corner;
        }
    }
    result.stats.pass_ms.emplace_back("outlines", milliseconds_since(start));
    return result;
}

} // namespace hf::render
