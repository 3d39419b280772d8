#pragma once
// The brush of --style brush (docs/rendering.md, "Colour styles"): a stroke k_brush_length times
// the pencil's, whose half width W p(u) follows a pressure profile along it (u in [0, 1] from its
// start) that rises fast and tapers to a point, varied per stroke by a hash of (block, k, seed).
// GLSL twin: glsl/render/brush.glsl (same names, same order).

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "host/render/hash.hpp"
#include "host/render/render_options.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render {

/// The brush stroke's length in pencil stroke lengths.
inline constexpr double k_brush_length = 1.5;
/// W, the half width at full pressure (pixels): k_brush_width + k_brush_width_range * hash.
inline constexpr double k_brush_width = 2.0;
inline constexpr double k_brush_width_range = 1.0;
/// Where the pressure is full (u): k_brush_rise + k_brush_rise_range * hash.
inline constexpr double k_brush_rise = 0.12;
inline constexpr double k_brush_rise_range = 0.12;
/// The exponent of the taper (1 - u)^taper: k_brush_taper + k_brush_taper_range * hash.
inline constexpr double k_brush_taper = 0.5;
inline constexpr double k_brush_taper_range = 0.5;
/// The share of the stroke's pressure where the profile is 0 (its ink pales towards the tips).
inline constexpr double k_brush_pressure_floor = 0.55;
/// The hashes of a stroke's shape use seeds seed + k_brush_seed + 3 k + 0, 1, 2.
inline constexpr std::uint32_t k_brush_seed = 16u;

/// A brush stroke's shape: W (pixels) and its profile's rise and taper.
struct BrushShape {
    double width = 0;
    double rise = 1;
    double taper = 1;
};

/// The shape of stroke `k` of block (bx, by).
inline BrushShape brush_shape(std::uint32_t bx, std::uint32_t by, int k, std::uint32_t seed) {
    const std::uint32_t s = seed + k_brush_seed + 3u * static_cast<std::uint32_t>(k);
    BrushShape shape;
    shape.width = k_brush_width + k_brush_width_range * hash01(bx, by, s);
    shape.rise = k_brush_rise + k_brush_rise_range * hash01(bx, by, s + 1u);
    shape.taper = k_brush_taper + k_brush_taper_range * hash01(bx, by, s + 2u);
    return shape;
}

/// The pressure profile p(u) = min(u / rise, 1) (1 - u)^taper on [0, 1], 0 outside: 0 at both
/// ends, most shortly after the rise.
inline double brush_profile(const BrushShape& shape, double u) {
    if (u < 0.0 || u > 1.0) {
        return 0.0;
    }
    return std::min(u / shape.rise, 1.0) * std::pow(1.0 - u, shape.taper);
}

/// Farthest a brush stroke of a block can cover from the block centre (pixels): the stroke's
/// centre (k_particle_reach), half its length and the widest W.
inline double brush_reach(double stroke_length) {
    return k_particle_reach + 0.5 * k_brush_length * stroke_length + k_brush_width +
           k_brush_width_range;
}

/// How far the strokes of `style` reach from their block's centre: brush_reach for the brush,
/// else stroke_reach.
inline double style_stroke_reach(Style style, double stroke_length) {
    return style == Style::Brush ? brush_reach(stroke_length) : stroke_reach(stroke_length);
}

/// Whether the stroke [a, b] of `shape` covers point `q`: q projects to u in [0, 1] on the axis
/// and lies closer to it than W p(u); `u` is set to the projection (0 for a degenerate stroke).
inline bool brush_covers(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b, const BrushShape& shape,
                         double& u) {
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    u = 0.0;
    if (len2 <= 0.0) {
        return false;
    }
    u = glm::dot(q - a, ab) / len2;
    return glm::length(q - (a + ab * u)) < shape.width * brush_profile(shape, u);
}

/// The pressure at u of a stroke pressed with `pressure`: paler towards the tips.
inline double brush_pressure(const BrushShape& shape, double pressure, double u) {
    return pressure *
           (k_brush_pressure_floor + (1.0 - k_brush_pressure_floor) * brush_profile(shape, u));
}

} // namespace hf::render
