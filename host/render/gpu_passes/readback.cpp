#include "host/render/gpu_passes/readback.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "host/cpu_reference/colour_strokes.hpp"
#include "host/cpu_reference/marching.hpp"
#include "host/cpu_reference/megapixels.hpp"
#include "host/cpu_reference/outline.hpp"
#include "host/cpu_reference/strokes.hpp"
#include "host/render/colour.hpp"
#include "host/render/gpu_passes/texels.hpp"
#include "host/render/stopwatch.hpp"

namespace hf::render::gpu_passes {

namespace {

std::size_t texel_count(int width, int height) {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

/// Counts one ray of `steps` steps and its evaluations.
void add_ray(RenderStats& stats, long long steps, long long evaluations, long long intervals) {
    ++stats.rays;
    stats.total_steps += steps;
    stats.max_steps = std::max(stats.max_steps, steps);
    stats.field_evaluations += evaluations;
    stats.interval_evaluations += intervals;
}

/// Calls visit(cx, cy, at) for the cells (tiles, blocks; `size` pixels a side) of `target`, a
/// target of `window`, whose top-left pixel is in `region`: the cell's place in the image and
/// its texel.
template <class Visit>
void for_owned_cells(const ImageRegion& region, const ImageRegion& window,
                     const host::FloatTarget& target, int size, Visit&& visit) {
    const int first_x = window.x / size;
    const int first_y = window.y / size;
    for (int cy = 0; cy < target.height(); ++cy) {
        for (int cx = 0; cx < target.width(); ++cx) {
            if (owns_cell(region, size, first_x + cx, first_y + cy)) {
                visit(first_x + cx, first_y + cy,
                      texel_count(target.width(), cy) + static_cast<std::size_t>(cx));
            }
        }
    }
}

/// The mega-pixel target's three attachments: E, direction and counts; particles 0 and 1;
/// particle 2 and the particle count.
struct BlockTexels {
    std::vector<float> blocks;
    std::vector<float> particles_01;
    std::vector<float> particles_2;
};

std::optional<BlockTexels> read_blocks(const host::FloatTarget& megapixels, std::string& error) {
    std::optional<std::vector<float>> blocks = megapixels.read_back(error);
    std::optional<std::vector<float>> particles_01 =
        blocks ? megapixels.read_back(error, 1) : std::nullopt;
    std::optional<std::vector<float>> particles_2 =
        particles_01 ? megapixels.read_back(error, 2) : std::nullopt;
    if (!particles_2) {
        return std::nullopt;
    }
    return BlockTexels{std::move(*blocks), std::move(*particles_01), std::move(*particles_2)};
}

/// The block of texel `at`, in the CPU reference's form; adds its ray to `stats`.
MegaPixel block_of(const BlockTexels& texels, std::size_t at, RenderStats& stats) {
    const float* texel = texels.blocks.data() + k_megapixel_channels * at;
    MegaPixel block;
    block.has_centre = texel[1] != 0.0f || texel[2] != 0.0f;
    block.e = texel[0];
    block.direction = block.has_centre ? glm::dvec2(texel[1], texel[2]) : glm::dvec2(1.0, 0.0);
    const float* p01 = texels.particles_01.data() + k_megapixel_channels * at;
    const float* p2 = texels.particles_2.data() + k_megapixel_channels * at;
    block.particles = {glm::dvec2(p01[0], p01[1]), glm::dvec2(p01[2], p01[3]),
                       glm::dvec2(p2[0], p2[1])};
    block.particle_count = static_cast<int>(p2[2]);
    const auto intervals = static_cast<long long>(std::floor(texel[3] / k_megapixel_interval_unit));
    const auto evaluations = static_cast<long long>(texel[3]) -
                             intervals * static_cast<long long>(k_megapixel_interval_unit);
    add_ray(stats, evaluations - (block.has_centre ? k_gradient_evaluations : 0), evaluations,
            intervals);
    return block;
}

/// The picture, the hit mask, the hits' t and the per-pixel counters of `region` into `result`,
/// read one channel of the window at a time into one scratch buffer: on llvmpipe a read-back
/// costs by the new memory it fills (a page fault per 4 KiB), which the window-sized targets'
/// whole texels made most of the frame's read-back time.
bool read_pixels(const GpuTargets& targets, const RenderOptions& options, const ImageRegion& region,
                 const ImageRegion& window, bool in_colour, RenderResult& result,
                 std::string& error) {
    const RenderOptions grey = grey_pass_options(options);
    RenderStats& stats = result.stats;
    const std::size_t count = region.pixel_count();
    std::vector<float> scratch(window.pixel_count());
    auto read = [&](const host::FloatTarget& target, int attachment, int channel) {
        return target.read_channel(attachment, channel, scratch, error);
    };
    // Calls visit(k, at) for pixel k of the region, texel `at` of the window.
    auto for_region = [&](auto&& visit) {
        for (int y = 0; y < region.height; ++y) {
            for (int x = 0; x < region.width; ++x) {
                visit(texel_count(region.width, y) + static_cast<std::size_t>(x),
                      texel_count(window.width, region.y - window.y + y) +
                          static_cast<std::size_t>(region.x - window.x + x));
            }
        }
    };
    result.image.width = region.width;
    result.image.height = region.height;
    result.image.pixels.resize(count);
    if (!read(*targets.image, 0, 0)) {
        return false;
    }
    for_region([&](std::size_t k, std::size_t at) {
        result.image.pixels[k] = static_cast<std::uint8_t>(scratch[at]);
    });
    if (in_colour) {
        result.colour.resize(3 * count);
        for (int c = 0; c < 3; ++c) {
            if (!read(*targets.colour, 0, c)) {
                return false;
            }
            for_region([&](std::size_t k, std::size_t at) {
                result.colour[3 * k + static_cast<std::size_t>(c)] = colour_byte(scratch[at]);
            });
        }
    }
    // Channel 0 of the pixel texels: grey, class and status (styles.glsl's encode_pixel).
    result.hit_mask.assign(count, 0);
    result.line_ink.assign(count, 0);
    if (!read(*targets.pixels, 0, 0)) {
        return false;
    }
    const bool line_mask = options.lines == Lines::Contour;
    for_region([&](std::size_t k, std::size_t at) {
        const float* texel = &scratch[at];
        result.hit_mask[k] = texel_hit(texel) ? 1 : 0;
        // As composite.frag inks them.
        if (grey.style != Style::Shaded && !line_mask) {
            result.line_ink[k] = texel_class(texel) == k_class_silhouette ? 1 : 0;
        }
        stats.cut_short += texel_status(texel) == k_status_cut_short ? 1 : 0;
    });
    if (line_mask) {
        if (!read(*targets.line_mask, 0, 0)) {
            return false;
        }
        if (grey.style != Style::Shaded) {
            for_region([&](std::size_t k, std::size_t at) {
                result.line_ink[k] = scratch[at] > 0.5f ? 1 : 0;
            });
        }
    }
    // Channels 1 to 3: the ray's steps, field and interval evaluations.
    stats.rays += static_cast<long long>(count);
    for (int c = 1; c <= 3; ++c) {
        if (!read(*targets.pixels, 0, c)) {
            return false;
        }
        long long total = 0;
        for_region([&](std::size_t, std::size_t at) {
            const auto value = static_cast<long long>(scratch[at]);
            total += value;
            if (c == 1) {
                stats.max_steps = std::max(stats.max_steps, value);
            }
        });
        (c == 1   ? stats.total_steps
         : c == 2 ? stats.field_evaluations
                  : stats.interval_evaluations) += total;
    }
    // t of the surface texels, last: a whole window's scratch becomes hit_t.
    if (!read(*targets.pixels, 1, 3)) {
        return false;
    }
    if (region == window) {
        result.hit_t = std::move(scratch);
    } else {
        result.hit_t.resize(count);
        for_region([&](std::size_t k, std::size_t at) { result.hit_t[k] = scratch[at]; });
    }
    return true;
}

} // namespace

std::optional<RenderResult> read_back(const GpuTargets& targets, const RenderOptions& options,
                                      const ImageRegion& region, const ImageRegion& window,
                                      bool in_colour, RenderStats stats, std::string& error) {
    const RenderOptions grey = grey_pass_options(options);
    const Clock::time_point readback_start = Clock::now();
    std::optional<BlockTexels> blocks;
    if (uses_megapixels(grey.style)) {
        blocks = read_blocks(*targets.megapixels, error);
        if (!blocks) {
            return std::nullopt;
        }
    }
    // The colour strokes' pencils come from the surface colours, as stroke.vert takes them; so
    // do the --svg colours of the strokes style's strokes of a model in colour.
    const bool colour_strokes = draws_colour_strokes(options.style);
    const bool tinted_strokes = in_colour && !colour_strokes && grey.style == Style::Strokes;
    ColourWindow surface_colours{window, glm::ivec2(options.width, options.height), {}};
    if (colour_strokes || tinted_strokes) {
        std::optional<std::vector<float>> texels = targets.surface_colour->read_back(error);
        if (!texels) {
            return std::nullopt;
        }
        surface_colours.texels.reserve(window.pixel_count());
        for (std::size_t k = 0; k < window.pixel_count(); ++k) {
            const float* texel = texels->data() + k_colour_channels * k;
            surface_colours.texels.emplace_back(texel[0], texel[1], texel[2], texel[3]);
        }
    }
    std::optional<std::vector<float>> tiles;
    if (options.marching == Marching::Interval) {
        tiles = targets.tiles->read_back(error);
        if (!tiles) {
            return std::nullopt;
        }
    }

    RenderResult result;
    result.stats = std::move(stats);
    if (tiles) {
        for_owned_cells(region, window, *targets.tiles, k_tile_size, [&](int, int, std::size_t at) {
            result.stats.interval_evaluations +=
                static_cast<long long>((*tiles)[k_tile_channels * at + 2]);
        });
    }
    // The mega-pixels, in the CPU reference's form: the strokes and their counters.
    if (blocks) {
        for_owned_cells(region, window, *targets.megapixels, targets.block,
                        [&](int bx, int by, std::size_t at) {
                            const MegaPixel block = block_of(*blocks, at, result.stats);
                            if (grey.style == Style::Strokes) {
                                const BlockStrokes strokes =
                                    colour_strokes ? colour_block_strokes(block, bx, by, options,
                                                                          surface_colours)
                                    : tinted_strokes
                                        ? tinted_block_strokes(block, bx, by, grey, surface_colours)
                                        : block_strokes(block, bx, by, grey);
                                result.strokes.insert(result.strokes.end(),
                                                      strokes.segments.begin(),
                                                      strokes.segments.begin() + strokes.count);
                            }
                        });
    }
    if (!read_pixels(targets, options, region, window, in_colour, result, error)) {
        return std::nullopt;
    }
    RenderStats& totals = result.stats;
    totals.pixels = static_cast<long long>(region.pixel_count());
    totals.hits = std::count(result.hit_mask.begin(), result.hit_mask.end(), std::uint8_t{1});
    totals.mean_steps =
        totals.rays > 0 ? static_cast<double>(totals.total_steps) / static_cast<double>(totals.rays)
                        : 0.0;
    totals.pass_ms.emplace_back("readback", milliseconds_since(readback_start));

    const Clock::time_point outline_start = Clock::now();
    result.outlines = trace_outlines(result.hit_mask, region.width, region.height);
    const glm::dvec2 corner(region.x, region.y);
    for (std::vector<glm::dvec2>& outline : result.outlines) {
        for (glm::dvec2& point : outline) {
            point += corner;
        }
    }
    totals.pass_ms.emplace_back("outlines", milliseconds_since(outline_start));
    return result;
}

} // namespace hf::render::gpu_passes
