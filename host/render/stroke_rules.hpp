#pragma once
// Pencil-stroke rules (docs/rendering.md, "Strokes"): Table 1 of the paper, the offsets of the
// extra strokes, the ink grey and the point-to-segment distance that decides inked pixels.
// GLSL twin: glsl/render/stroke_rules.glsl (same names, same order).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "host/render/hash.hpp"

namespace hf::render {

/// Most strokes a mega-pixel can get from Table 1.
inline constexpr int k_max_strokes = 3;
/// Most strokes a mega-pixel can get with --crosshatch: Table 1's 3 and 2 across them.
inline constexpr int k_max_block_strokes = 5;
/// Ink grey of a stroke is this times E_block (0 black .. 1 white).
inline constexpr double k_stroke_ink = 0.75;
/// A pixel is inked when its centre is closer than this to the stroke segment (pixels). Not
/// 0.5: a stroke at 30 or 60 degrees through a pixel centre (the isometric cube's faces) passes
/// exactly 0.5 from the centres beside it, which float and double would put on either side.
inline constexpr double k_stroke_half_width = 0.49;
/// Below this length the screen stroke direction falls back to (1, 0).
inline constexpr double k_min_direction_length = 1e-6;
/// StrokeDirection::Form: below this screen length of s the direction turns towards the
/// hatching direction, fully at 0.
inline constexpr double k_flat_direction = 0.5;
/// StrokeAnchor::Surface: the side of the object-space cells that hold one stroke particle
/// each, in pixels of the unzoomed view 0,0 of a cube's box: a face towards the viewer has
/// about 6 particles per 8x8 block, more than Table 1's 3 strokes.
inline constexpr double k_particle_pixels = 3.2;
/// StrokeAnchor::Surface: the particle search reaches this far on screen from the centre ray's
/// image point (half a block's diagonal, pixels) ...
inline constexpr double k_block_half_diagonal = 5.656854249492381;
/// ... divided by |cos(n, v)|, but by no less than this (grazing surfaces may get fewer), and
/// never more than this many cells along each axis.
inline constexpr double k_min_particle_facing = 0.35;
inline constexpr int k_max_particle_radius = 6;
/// StrokeAnchor::Surface: where the cell grid starts, in cells from the box's min corner: not
/// a simple fraction, so that no row of block centres lies on a cell boundary (where float and
/// double would pick different cells).
inline constexpr double k_cell_phase[3] = {0.31831, 0.27183, 0.14142};
/// StrokeAnchor::Surface: farthest a particle a block owns lies from the block's stroke centre
/// (the half diagonal from the image point (8 bx + 4, 8 by + 4) and the half pixel to C).
inline constexpr double k_particle_reach = 6.4;

/// #{entries of D(8) greater than `intensity`}, i.e. the dither count of a mega-pixel with
/// intensity I = 64 E: D(8) holds each of 0..63 once, so this is clamp(63 - floor(I), 0, 64).
inline int black_count(double intensity) {
    return std::clamp(63 - static_cast<int>(std::floor(intensity)), 0, 64);
}

/// Table 1: black 0-9 -> 0, 10-32 -> 1, 33-48 -> 2, 49-64 -> 3 strokes.
inline int strokes_for_black_count(int black) {
    if (black <= 9) {
        return 0;
    }
    if (black <= 32) {
        return 1;
    }
    if (black <= 48) {
        return 2;
    }
    return 3;
}

/// Unit screen direction (x right, y down) of the strokes of a block whose centre ray has
/// direction `v` and unit outward normal `n`: s = v x grad with grad along -n, in screen
/// coordinates (dot(s, right), -dot(s, up)), normalized; (1, 0) when shorter than 1e-6.
inline glm::dvec2 stroke_direction(const glm::dvec3& v, const glm::dvec3& n,
                                   const glm::dvec3& right, const glm::dvec3& up) {
    glm::dvec3 s = glm::cross(v, -n);
    glm::dvec2 screen = glm::dvec2(glm::dot(s, right), -glm::dot(s, up));
    double len = glm::length(screen);
    if (len < k_min_direction_length) {
        return glm::dvec2(1.0, 0.0);
    }
    return screen / len;
}

/// Farthest a stroke of a block can ink from the block centre, in pixels: the stroke's centre
/// (a particle within k_particle_reach, or the offset |p (2.5 + u1) + s (u2 - 0.5) 2| < 4.5),
/// half the stroke length and the half width.
inline double stroke_reach(double stroke_length) {
    return k_particle_reach + 0.5 * stroke_length + k_stroke_half_width;
}

/// The unit screen direction (x right, y down) of the hatch angle `degrees`, counted
/// anticlockwise from the image's x axis as artists measure it: 45 runs from lower left to
/// upper right.
inline glm::dvec2 hatch_screen_direction(double degrees) {
    const double a = glm::radians(degrees);
    return glm::dvec2(std::cos(a), -std::sin(a));
}

/// The screen direction of the hatching on a surface with unit normal n: the screen direction
/// `hatch` (hatch_screen_direction) as a vector w of the view plane, projected onto the tangent
/// plane (w - n dot(n, w)) and back onto the screen. It is continuous in n, and equal to `hatch`
/// where the surface faces the viewer; it degenerates only where n lies along w in the view
/// plane, at the silhouette, where form_direction follows s.
inline glm::dvec2 hatch_direction(const glm::dvec3& n, const glm::dvec3& right,
                                  const glm::dvec3& up, glm::dvec2 hatch) {
    glm::dvec3 w = hatch.x * right - hatch.y * up;
    glm::dvec3 h = w - n * glm::dot(n, w);
    return glm::dvec2(glm::dot(h, right), -glm::dot(h, up));
}

/// A unit screen direction as a doubled angle (cos 2a, sin 2a): strokes have no sense, so
/// directions u and -u are the same and blend without cancelling.
inline glm::dvec2 doubled_angle(glm::dvec2 u) {
    return glm::dvec2(u.x * u.x - u.y * u.y, 2.0 * u.x * u.y);
}

/// StrokeDirection::Form: the screen direction of s (as stroke_direction) blended, by doubled
/// angles, with hatch_direction(n, right, up, hatch), the weight of the hatching 1 - t^2 (3 - 2t)
/// for t = min(|s_screen| / k_flat_direction, 1); `hatch` where the blend vanishes.
inline glm::dvec2 form_direction(const glm::dvec3& v, const glm::dvec3& n, const glm::dvec3& right,
                                 const glm::dvec3& up, glm::dvec2 hatch) {
    glm::dvec3 s = glm::cross(v, -n);
    glm::dvec2 screen = glm::dvec2(glm::dot(s, right), -glm::dot(s, up));
    double len = glm::length(screen);
    glm::dvec2 h = hatch_direction(n, right, up, hatch);
    double hatch_len = glm::length(h);
    double t = std::min(len / k_flat_direction, 1.0);
    double weight = 1.0 - t * t * (3.0 - 2.0 * t);
    glm::dvec2 a = len >= k_min_direction_length ? doubled_angle(screen / len) : glm::dvec2(0.0);
    glm::dvec2 b =
        hatch_len >= k_min_direction_length ? doubled_angle(h / hatch_len) : glm::dvec2(0.0);
    glm::dvec2 d = (1.0 - weight) * a + weight * b;
    if (glm::length(d) < k_min_direction_length) {
        return hatch;
    }
    double angle = 0.5 * std::atan2(d.y, d.x);
    return glm::dvec2(std::cos(angle), std::sin(angle));
}

/// Centre offset of stroke `k` (0, 1, 2) of block (bx, by) from the block centre, in pixels;
/// `s` is the unit screen direction. offset_0 = 0; with p = (-s.y, s.x),
/// u1 = hash01(bx, by, seed + 2k), u2 = hash01(bx, by, seed + 2k + 1):
/// offset_1 = p (2.5 + u1) + s (u2 - 0.5) 2, offset_2 = -p (2.5 + u1) + s (u2 - 0.5) 2.
/// Cross strokes k = 3, 4 (which run along p): offset = +-s (1.5 + u1).
inline glm::dvec2 stroke_offset(int k, glm::dvec2 s, std::uint32_t bx, std::uint32_t by,
                                std::uint32_t seed) {
    if (k == 0) {
        return glm::dvec2(0.0);
    }
    glm::dvec2 p = glm::dvec2(-s.y, s.x);
    double u1 = hash01(bx, by, seed + 2u * static_cast<std::uint32_t>(k));
    double u2 = hash01(bx, by, seed + 2u * static_cast<std::uint32_t>(k) + 1u);
    if (k >= k_max_strokes) {
        return (k == 3 ? 1.0 : -1.0) * s * (1.5 + u1);
    }
    double side = (k == 1) ? 1.0 : -1.0;
    return side * p * (2.5 + u1) + s * (u2 - 0.5) * 2.0;
}

/// Ink grey (0 black .. 1 white) of the strokes of a block with light E_block.
inline double stroke_grey(double e_block) { return k_stroke_ink * e_block; }

/// Distance from point `q` to the segment [a, b] (pixels); a degenerate segment is a point.
inline double segment_distance(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = (len2 > 0.0) ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(q - (a + ab * t));
}

} // namespace hf::render
