#pragma once
// The colour pencil (docs/rendering.md, "Colour styles"): the pencil each stroke is drawn with,
// the ink of a stroke at its pressure, the paper grain the pencil skips over and the shade of the
// contours. GLSL twin: glsl/render/pencil_colour.glsl (same names, same order).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "host/render/hash.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render {

/// The shadow pencil of the cross strokes: this share of the local colour mixed k_shadow_mix of
/// the way towards the blue-violet k_shadow_hue.
inline constexpr double k_shadow_share = 0.55;
inline constexpr double k_shadow_hue[3] = {0.30, 0.24, 0.55};
inline constexpr double k_shadow_mix = 0.3;
/// Contours are drawn in this share of the local colour.
inline constexpr double k_contour_shade = 0.35;
/// The paper grain: value noise of two octaves, k_grain_frequency lattice cells per pixel (a
/// cell 2.67 pixels wide) and twice that with weight k_grain_fine_weight; powers of two times
/// small integers, so that the lattice point of a pixel is exact in float.
inline constexpr double k_grain_frequency = 0.375;
inline constexpr double k_grain_fine_weight = 0.35;
/// The grain's seeds: seed + k_grain_seed (coarse) and one more (fine).
inline constexpr std::uint32_t k_grain_seed = 1000u;
/// The tooth: 0 (the pencil skips) where the grain is below k_tooth_low, 1 above k_tooth_high,
/// linear between.
inline constexpr double k_tooth_low = 0.3;
inline constexpr double k_tooth_high = 0.55;

/// The pencil of stroke `k` over a surface of colour `local`: the local colour for Table 1's
/// strokes, the shadow pencil for the cross strokes (k >= k_max_strokes).
inline glm::dvec3 pencil_colour(const glm::dvec3& local, int k) {
    if (k < k_max_strokes) {
        return local;
    }
    return glm::mix(k_shadow_share * local,
                    glm::dvec3(k_shadow_hue[0], k_shadow_hue[1], k_shadow_hue[2]), k_shadow_mix);
}

/// The ink a pencil leaves at `pressure` (0 none .. 1 full) on white: 1 - pressure (1 - pencil).
inline glm::dvec3 stroke_rgb(const glm::dvec3& pencil, double pressure) {
    return glm::dvec3(1.0) - pressure * (glm::dvec3(1.0) - pencil);
}

/// The pressure of a stroke of grey `grey` (stroke_grey: 0 black .. 1 white): 1 - grey.
inline double stroke_pressure(double grey) { return 1.0 - grey; }

/// The image pixel whose surface colour a stroke takes: the pixel of its midpoint, clamped into
/// the image (width, height).
inline glm::ivec2 stroke_colour_pixel(glm::dvec2 mid, glm::ivec2 image_size) {
    return glm::clamp(
        glm::ivec2(static_cast<int>(std::floor(mid.x)), static_cast<int>(std::floor(mid.y))),
        glm::ivec2(0), image_size - 1);
}

/// Value noise at `p` (lattice units): the lattice values hash01(x, y, seed) mixed bilinearly
/// with smoothstep weights.
inline double grain_noise(glm::dvec2 p, std::uint32_t seed) {
    const glm::dvec2 cell = glm::floor(p);
    const glm::dvec2 f = p - cell;
    const glm::dvec2 w = f * f * (3.0 - 2.0 * f);
    const auto x = static_cast<std::uint32_t>(static_cast<int>(cell.x));
    const auto y = static_cast<std::uint32_t>(static_cast<int>(cell.y));
    const double a = hash01(x, y, seed);
    const double b = hash01(x + 1u, y, seed);
    const double c = hash01(x, y + 1u, seed);
    const double d = hash01(x + 1u, y + 1u, seed);
    return glm::mix(glm::mix(a, b, w.x), glm::mix(c, d, w.x), w.y);
}

/// The paper grain (0..1) at image pixel `pixel`, fixed to the paper (screen): two octaves of
/// grain_noise at the pixel's centre.
inline double paper_grain(glm::ivec2 pixel, std::uint32_t seed) {
    const glm::dvec2 p = (glm::dvec2(pixel) + 0.5) * k_grain_frequency;
    const double coarse = grain_noise(p, seed + k_grain_seed);
    const double fine = grain_noise(2.0 * p, seed + k_grain_seed + 1u);
    return glm::mix(coarse, fine, k_grain_fine_weight);
}

/// How much of a pencil's ink the paper takes at `pixel` (0 skips .. 1 all).
inline double paper_tooth(glm::ivec2 pixel, std::uint32_t seed) {
    return std::clamp((paper_grain(pixel, seed) - k_tooth_low) / (k_tooth_high - k_tooth_low), 0.0,
                      1.0);
}

/// A pixel of ink `ink` (the strokes over it, 1 where none) on white paper of tooth `tooth`:
/// mix(paper, ink, tooth).
inline glm::dvec3 pencil_on_paper(const glm::dvec3& ink, double tooth) {
    return glm::dvec3(1.0) - tooth * (glm::dvec3(1.0) - ink);
}

/// The colour of a contour over a surface of colour `local`.
inline glm::dvec3 contour_colour(const glm::dvec3& local) { return k_contour_shade * local; }

} // namespace hf::render
