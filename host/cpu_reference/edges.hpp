#pragma once
// Contour and crease lines (docs/rendering.md, "Lines"): each pixel's hit as a surfel, the
// rules that decide where two neighbouring pixels are not one smooth surface, and the line
// mask drawn line_width pixels wide. Shader counterpart: glsl/render/edges.glsl (the rules)
// and glsl/render/lines.frag (edge_flags, is_line_pixel).

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "host/render/camera.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Two hits a pixel distance d apart are not one surface when either lies farther than
/// k_depth_break * d footprints from the other's tangent plane.
inline constexpr double k_depth_break = 3.0;

/// What a pixel owns of the edge to a neighbour (pair_edge): the near side of a contour, or
/// either side of a crease.
inline constexpr int k_edge_contour = 1;
inline constexpr int k_edge_crease = 2;
/// The flags of a pixel (edge_flags): bit k for a contour to neighbour k (+x, -x, +y, -y), bit
/// 4 + k for a crease, and k_edge_crease_centre for a crease through the pixel (its two
/// neighbours along an axis differ by more than the crease angle while neither differs that much
/// from it: the pixel's gradient straddles the crease, its normal lies between).
inline constexpr int k_edge_crease_centre = 256;

inline int contour_bit(int k) { return 1 << k; }
inline int crease_bit(int k) { return 1 << (4 + k); }

/// The flag bits of pair_edge's answer `edge` for neighbour k.
inline int edge_bits(int k, int edge) {
    return edge == k_edge_contour ? contour_bit(k) : (edge == k_edge_crease ? crease_bit(k) : 0);
}

/// One pixel's hit: point, unit outward normal, ray parameter t and the size of a pixel there
/// (model units). A miss has hit false and t = -1.
struct Surfel {
    bool hit = false;
    glm::dvec3 p{0.0};
    glm::dvec3 n{0.0};
    double t = -1;
    double footprint = 0;
};

/// cos(crease_angle) of `options`.
double cos_crease(const RenderOptions& options);

/// Width in model units of one pixel at ray parameter t: the pixel size (orthographic), or t
/// times the angle of a pixel (perspective).
double pixel_footprint(const Camera& camera, double t);

/// The surfel of pixel (i, j) whose ray found the outward normal `n` at parameter `t`
/// (t < 0: a miss), as the line pass rebuilds it from the surface texel.
Surfel make_surfel(const Camera& camera, int i, int j, const glm::dvec3& n, double t);

/// Whether hits a and b, `distance` pixels apart, are not one surface.
bool depth_break(const Surfel& a, const Surfel& b, double distance);

/// What pixel a owns of the edge between it and its 4-neighbour b (k_edge_* or 0): a contour
/// when a hit and b missed, or when they are not one surface and a is the nearer; a crease when
/// they are one surface and their normals differ by more than the crease angle.
int pair_edge(const Surfel& a, const Surfel& b, double cos_crease);

/// Whether pixel a, one surface with its neighbours m and p on either side along an axis, has a
/// crease through it: the normals of m and p differ by more than the crease angle.
bool crease_through(const Surfel& a, const Surfel& m, const Surfel& p, double cos_crease);

/// The line mask of a W x H image of surfels (row-major): 1 where a pixel is on a contour or
/// crease line, else 0. The rules read only the surfels and the pixels' offsets from each
/// other, so the surfels may be a render window's (made at the whole image's pixels); the
/// array's edges count as the image's, which is right for the pixels of the window's region.
std::vector<std::uint8_t> line_mask(const std::vector<Surfel>& surfels, int width, int height,
                                    const RenderOptions& options);

} // namespace hf::render
