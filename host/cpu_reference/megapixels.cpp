#include "host/cpu_reference/megapixels.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "host/render/hash.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render {

int megapixel_size(Style style) { return style == Style::Dither4 ? 4 : 8; }

bool uses_megapixels(Style style) {
    return style == Style::Dither8 || style == Style::Dither4 || style == Style::Random ||
           style == Style::Strokes;
}

int megapixel_count(int pixels, int n) { return (pixels + n - 1) / n; }

void select_particles(const RenderSetup& setup, const glm::dvec3& p, const glm::dvec3& n,
                      const glm::dvec3& v, int bx, int by, MegaPixel& block) {
    const Camera& camera = setup.camera_;
    const double size = setup.particle_size_;
    const std::uint32_t seed = setup.options_.seed;
    const glm::dvec3 phase(k_cell_phase[0], k_cell_phase[1], k_cell_phase[2]);
    const glm::dvec3 g = (p - camera.box_min_) / size + phase;
    const glm::dvec3 an = glm::abs(n);
    const int w = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    const int ua = (w + 1) % 3;
    const int va = (w + 2) % 3;
    const double footprint =
        camera.perspective_ ? glm::dot(p - camera.eye_, camera.forward_) * 2.0 *
                                  camera.tan_half_fov_ / static_cast<double>(camera.height_)
                            : camera.pixel_size_;
    const double reach = k_block_half_diagonal * footprint /
                         std::max(std::abs(glm::dot(n, v)), k_min_particle_facing);
    const int radius =
        std::min(static_cast<int>(std::ceil(reach / size)), k_max_particle_radius);
    const glm::ivec3 base = glm::ivec3(glm::floor(g));
    std::array<double, 3> ranks = {2.0, 2.0, 2.0};
    int owned = 0;
    for (int du = -radius; du <= radius; ++du) {
        for (int dv = -radius; dv <= radius; ++dv) {
            glm::ivec3 column = base;
            column[ua] += du;
            column[va] += dv;
            // Where the tangent plane crosses the middle of the column.
            const double mu = static_cast<double>(column[ua]) + 0.5 - g[ua];
            const double mv = static_cast<double>(column[va]) + 0.5 - g[va];
            const double wc = g[w] - (n[ua] * mu + n[va] * mv) / n[w];
            const int w0 = static_cast<int>(std::floor(wc));
            for (int dw = -1; dw <= 1; ++dw) {
                glm::ivec3 cell = column;
                cell[w] = w0 + dw;
                const std::uint32_t key =
                    hash(static_cast<std::uint32_t>(cell.x), static_cast<std::uint32_t>(cell.y),
                         static_cast<std::uint32_t>(cell.z));
                const glm::dvec3 jitter(hash01(key, 1u, seed), hash01(key, 2u, seed),
                                        hash01(key, 3u, seed));
                const glm::dvec3 x = camera.box_min_ + (glm::dvec3(cell) - phase + jitter) * size;
                const double h = glm::dot(n, x - p);
                if (std::abs(h) >= 0.5 * size) {
                    continue;
                }
                glm::dvec2 q = camera.image_point(x - n * h);
                if (static_cast<int>(std::floor(q.x / 8.0)) != bx ||
                    static_cast<int>(std::floor(q.y / 8.0)) != by) {
                    continue;
                }
                ++owned;
                double rank = hash01(key, 4u, seed);
                for (std::size_t s = 0; s < 3; ++s) {
                    if (rank < ranks[s]) {
                        std::swap(rank, ranks[s]);
                        std::swap(q, block.particles[s]);
                    }
                }
            }
        }
    }
    block.particle_count = std::min(owned, 3);
}

MegaPixel shade_megapixel(hf::Evaluator& f, const RenderSetup& setup, int n, int bx, int by,
                          const TileBound* tile) {
    double half = 0.5 * static_cast<double>(n);
    const glm::dvec2 point(static_cast<double>(n * bx) + half, static_cast<double>(n * by) + half);
    RaySample centre = trace_ray(f, setup, point.x, point.y, tile);
    MegaPixel block;
    block.steps = centre.steps;
    block.intervals = centre.intervals;
    if (!centre.hit || centre.cut) {
        return block;
    }
    block.has_centre = true;
    block.e = centre.e;
    const RenderOptions& options = setup.options_;
    block.direction =
        options.stroke_direction == StrokeDirection::Form
            ? form_direction(centre.v, centre.n, setup.camera_.right_, setup.camera_.up_,
                             setup.hatch_)
            : stroke_direction(centre.v, centre.n, setup.camera_.right_, setup.camera_.up_);
    if (options.stroke_anchor == StrokeAnchor::Surface && options.style == Style::Strokes) {
        select_particles(setup, centre.p, centre.n, centre.v, bx, by, block);
    }
    return block;
}

} // namespace hf::render
