#include "host/cpu_reference/cpu_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "hf2glsl/evaluator.hpp"
#include "host/cpu_reference/edges.hpp"
#include "host/cpu_reference/megapixels.hpp"
#include "host/cpu_reference/outline.hpp"
#include "host/cpu_reference/parallel_rows.hpp"
#include "host/cpu_reference/shading.hpp"
#include "host/cpu_reference/strokes.hpp"
#include "host/cpu_reference/styles.hpp"
#include "host/render/stopwatch.hpp"

namespace hf::render {

namespace {

std::size_t index_of(int x, int y, int width) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
}

/// The block grid of a render: n x n blocks, blocks_x x blocks_y of them, row-major.
struct BlockGrid {
    int n = 8;
    int blocks_x = 0;
    int blocks_y = 0;
    std::vector<MegaPixel> blocks; ///< empty when the style does not use them
};

/// Per-ray step counts, summed in a fixed order so the stats do not depend on the threads.
struct StepTally {
    long long rays = 0;
    long long total = 0;
    long long max = 0;

    void add(int steps) {
        ++rays;
        total += steps;
        max = std::max(max, static_cast<long long>(steps));
    }
};

/// The tile bounds of the interval marching, tiles_x x tiles_y of them, row-major; empty for
/// the other methods (rays then start at t0).
struct TileGrid {
    int tiles_x = 0;
    int tiles_y = 0;
    std::vector<TileBound> tiles;

    /// The bound of the tile holding image point (px, py); nullptr without tiles.
    const TileBound* at(double px, double py) const {
        if (tiles.empty()) {
            return nullptr;
        }
        const int tx = std::clamp(static_cast<int>(std::floor(px / k_tile_size)), 0, tiles_x - 1);
        const int ty = std::clamp(static_cast<int>(std::floor(py / k_tile_size)), 0, tiles_y - 1);
        return &tiles[index_of(tx, ty, tiles_x)];
    }
};

void add_counts(RenderStats& stats, const EvaluationCounts& counts) {
    stats.field_evaluations += counts.points;
    stats.interval_evaluations += counts.intervals;
}

/// Pass "tiles" (interval marching only): the bound of every k_tile_size x k_tile_size tile.
TileGrid tile_pass(const RenderSetup& setup, const hf::Evaluator& prototype, int threads,
                   RenderStats& stats) {
    TileGrid grid;
    if (setup.march_.marching != Marching::Interval) {
        return grid;
    }
    Clock::time_point start = Clock::now();
    grid.tiles_x = megapixel_count(setup.options_.width, k_tile_size);
    grid.tiles_y = megapixel_count(setup.options_.height, k_tile_size);
    grid.tiles.resize(index_of(0, grid.tiles_y, grid.tiles_x));
    add_counts(stats, parallel_rows(grid.tiles_y, threads, prototype, [&](hf::Evaluator& f, int ty) {
        for (int tx = 0; tx < grid.tiles_x; ++tx) {
            grid.tiles[index_of(tx, ty, grid.tiles_x)] =
                tile_bound(f, setup.camera_, setup.march_, tx, ty);
        }
    }));
    stats.pass_ms.emplace_back("tiles", milliseconds_since(start));
    return grid;
}

/// Pass "megapixels": the centre ray of every block (styles that use blocks only).
BlockGrid megapixel_pass(const RenderSetup& setup, const hf::Evaluator& prototype, int threads,
                         const TileGrid& tiles, RenderStats& stats, StepTally& tally) {
    const RenderOptions& options = setup.options_;
    BlockGrid grid;
    grid.n = megapixel_size(options.style);
    grid.blocks_x = megapixel_count(options.width, grid.n);
    grid.blocks_y = megapixel_count(options.height, grid.n);
    if (!uses_megapixels(options.style)) {
        return grid;
    }
    Clock::time_point start = Clock::now();
    grid.blocks.resize(index_of(0, grid.blocks_y, grid.blocks_x));
    const double half = 0.5 * static_cast<double>(grid.n);
    add_counts(stats, parallel_rows(grid.blocks_y, threads, prototype, [&](hf::Evaluator& f, int by) {
        for (int bx = 0; bx < grid.blocks_x; ++bx) {
            grid.blocks[index_of(bx, by, grid.blocks_x)] = shade_megapixel(
                f, setup, grid.n, bx, by,
                tiles.at(static_cast<double>(grid.n * bx) + half,
                         static_cast<double>(grid.n * by) + half));
        }
    }));
    for (const MegaPixel& block : grid.blocks) {
        tally.add(block.steps);
    }
    stats.pass_ms.emplace_back("megapixels", milliseconds_since(start));
    return grid;
}

/// Pass "pixels": every pixel's own ray and its grey in the style, and its surfel (what the
/// GPU's surface target holds). Fills the hit mask.
void pixel_pass(const RenderSetup& setup, const hf::Evaluator& prototype, int threads,
                const TileGrid& tiles, const BlockGrid& grid, RenderResult& result,
                StepTally& tally, std::vector<Surfel>& surfels) {
    Clock::time_point start = Clock::now();
    const int width = setup.options_.width;
    const int height = setup.options_.height;
    GreyImage& image = result.image;
    image.width = width;
    image.height = height;
    image.pixels.assign(index_of(0, height, width), k_white);
    std::vector<std::uint8_t>& hit = result.hit_mask;
    hit.assign(image.pixels.size(), 0);
    result.line_ink.assign(image.pixels.size(), 0);
    const bool inks_lines = setup.options_.style != Style::Shaded;
    std::vector<int> steps(image.pixels.size(), 0);
    surfels.assign(image.pixels.size(), Surfel{});
    const bool contour = setup.options_.lines == Lines::Contour;
    const MegaPixel no_block;
    add_counts(result.stats, parallel_rows(height, threads, prototype, [&](hf::Evaluator& f, int j) {
        for (int i = 0; i < width; ++i) {
            const double px = static_cast<double>(i) + 0.5;
            const double py = static_cast<double>(j) + 0.5;
            RaySample pixel = trace_ray(f, setup, px, py, tiles.at(px, py));
            const std::size_t k = index_of(i, j, width);
            if (pixel.hit) {
                surfels[k] = make_surfel(setup.camera_, i, j, pixel.n, pixel.t);
            }
            if (contour) {
                pixel.silhouette = false;
            }
            const MegaPixel& block =
                grid.blocks.empty()
                    ? no_block
                    : grid.blocks[index_of(i / grid.n, j / grid.n, grid.blocks_x)];
            image.pixels[k] = pixel_grey(setup, pixel, block, i, j);
            hit[k] = pixel.hit ? 1 : 0;
            result.line_ink[k] = pixel.hit && pixel.silhouette && inks_lines ? 1 : 0;
            steps[k] = pixel.steps;
        }
    }));
    for (int s : steps) {
        tally.add(s);
    }
    result.stats.pixels = static_cast<long long>(hit.size());
    result.stats.hits = std::count(hit.begin(), hit.end(), std::uint8_t{1});
    result.stats.pass_ms.emplace_back("pixels", milliseconds_since(start));
}

/// Pass "strokes": each block's segments (kept in result.strokes in block order), then their
/// ink on every pixel that is not background.
void stroke_pass(const RenderSetup& setup, const hf::Evaluator& prototype, int threads,
                 const BlockGrid& grid, const std::vector<std::uint8_t>& hit,
                 RenderResult& result) {
    Clock::time_point start = Clock::now();
    const RenderOptions& options = setup.options_;
    std::vector<BlockStrokes> strokes(grid.blocks.size());
    for (int by = 0; by < grid.blocks_y; ++by) {
        for (int bx = 0; bx < grid.blocks_x; ++bx) {
            BlockStrokes& block = strokes[index_of(bx, by, grid.blocks_x)];
            block = block_strokes(grid.blocks[index_of(bx, by, grid.blocks_x)], bx, by, options);
            for (int k = 0; k < block.count; ++k) {
                result.strokes.push_back(block.segments[static_cast<std::size_t>(k)]);
            }
        }
    }
    parallel_rows(options.height, threads, prototype, [&](hf::Evaluator&, int j) {
        for (int i = 0; i < options.width; ++i) {
            if (hit[index_of(i, j, options.width)] == 0) {
                continue;
            }
            std::uint8_t& grey = result.image.pixels[index_of(i, j, options.width)];
            grey = std::min(grey, grey_byte(stroke_ink(i, j, strokes, grid.blocks_x, grid.blocks_y,
                                                       options.stroke_length)));
        }
    });
    result.stats.pass_ms.emplace_back("strokes", milliseconds_since(start));
}

/// Pass "lines" (--lines contour): the line mask from the surfels, drawn black in every style
/// but shaded (the GPU does this in its composite pass).
void line_pass(const RenderSetup& setup, const std::vector<Surfel>& surfels, RenderResult& result) {
    Clock::time_point start = Clock::now();
    const RenderOptions& options = setup.options_;
    const std::vector<std::uint8_t> mask =
        line_mask(surfels, options.width, options.height, options);
    if (options.style != Style::Shaded) {
        for (std::size_t k = 0; k < mask.size(); ++k) {
            if (mask[k] != 0) {
                result.image.pixels[k] = k_black;
                result.line_ink[k] = 1;
            }
        }
    }
    result.stats.pass_ms.emplace_back("lines", milliseconds_since(start));
}

} // namespace

RenderResult render_cpu(const CompileResult& model, const RenderOptions& options, int threads) {
    if (!model.ok || !model.program) {
        throw std::invalid_argument("render_cpu needs a successful compile");
    }
    if (options.width <= 0 || options.height <= 0) {
        throw std::invalid_argument("render_cpu needs a positive image size");
    }
    const RenderSetup setup(options);
    const hf::Evaluator prototype(model.program, options.params);
    RenderResult result;
    StepTally tally;

    const TileGrid tiles = tile_pass(setup, prototype, threads, result.stats);
    const BlockGrid grid = megapixel_pass(setup, prototype, threads, tiles, result.stats, tally);
    std::vector<Surfel> surfels;
    pixel_pass(setup, prototype, threads, tiles, grid, result, tally, surfels);
    if (options.lines == Lines::Contour) {
        line_pass(setup, surfels, result);
    }
    result.hit_t.resize(surfels.size());
    for (std::size_t k = 0; k < surfels.size(); ++k) {
        result.hit_t[k] = static_cast<float>(surfels[k].t);
    }
    if (options.style == Style::Strokes) {
        stroke_pass(setup, prototype, threads, grid, result.hit_mask, result);
    }

    // Pass "outlines": the boundary of the hit mask (RenderResult::outlines).
    Clock::time_point start = Clock::now();
    result.outlines = trace_outlines(result.hit_mask, options.width, options.height);
    result.stats.pass_ms.emplace_back("outlines", milliseconds_since(start));

    result.stats.max_steps = tally.max;
    result.stats.mean_steps =
        tally.rays > 0 ? static_cast<double>(tally.total) / static_cast<double>(tally.rays) : 0.0;
    return result;
}

} // namespace hf::render
