#pragma once
// `--style watercolour` (docs/rendering.md, "Watercolour"): washes of the surface's colour with
// darkened wet edges, granulation, density variation, a paper texture and wobbling boundaries,
// lighter where the light is strong (after Curtis et al. 1997 and Bousseau et al. 2006). The
// grey passes run as shaded; the colour pass makes every pixel's wash from its light (grey /
// 255), its surface colour, its hit point in object space and the surface colours around it.
// GLSL twin: glsl/render/watercolour.glsl (same names, same arithmetic in float).

#include <cmath>
#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "host/render/camera.hpp"

namespace hf::render {

/// The paper's colour (RGB 0..1), before its texture.
inline constexpr double k_paper_rgb[3] = {0.98, 0.965, 0.93};
/// Radius (pixels) of the disc searched for a wash's boundary; the window margin of the style.
inline constexpr int k_wash_radius = 6;
/// Two surface colours belong to one wash when no channel differs by more than this.
inline constexpr double k_wash_tolerance = 0.2;
/// A step in the light (0..1) of more than this lays a second wash over the first.
inline constexpr double k_wash_light_step = 0.2;
/// Wet edge: density times 1 + k_wet_edge exp(-d / k_wet_edge_width) at d pixels inside.
inline constexpr double k_wet_edge = 1.0;
inline constexpr double k_wet_edge_width = 1.5;
/// The boundary is pulled inwards by up to this many pixels (object-space noise).
inline constexpr double k_wobble_pixels = 2.5;
/// Lattice cells of the noises: granulation and wobble in wash units (about a pixel), the
/// density variation's as a share of the bbox diagonal, the paper's in pixels.
inline constexpr double k_granulation_cell = 2.0;
inline constexpr double k_wobble_cell = 10.0;
inline constexpr double k_blotch_cell = 0.3;
inline constexpr double k_paper_cell = 3.0;
/// Seeds of the noises, added to RenderOptions::seed.
inline constexpr std::uint32_t k_granulation_salt = 101u;
inline constexpr std::uint32_t k_blotch_salt = 102u;
inline constexpr std::uint32_t k_wobble_salt = 103u;
inline constexpr std::uint32_t k_paper_salt = 104u;

/// The wash unit (model units): D / (sqrt(3) max(W, H) zoom), a pixel of a cube's box at view
/// 0,0 whatever the view, so that the object-space noises keep their size while it turns.
double wash_unit(const Camera& camera, double zoom);

/// Value noise in [0, 1) at `q` (lattice units): hash01 of the 8 lattice corners around q
/// (hash01(x, hash(y, z, seed), seed)), blended by smoothstep weights; continuous in q.
double value_noise(const glm::dvec3& q, std::uint32_t seed);

/// The paper's texture at pixel (i, j) of the image, in [0, 1): 2D value noise of cell
/// k_paper_cell pixels (z = 0) mixed with a per-pixel grain, fixed on the screen.
double paper_texture(int i, int j, std::uint32_t seed);

/// The paper's colour with its texture `paper` (0..1).
glm::dvec3 paper_colour(double paper);

/// The pigment's density of a wash pixel: a base wash lower where the light (0..1) is strong,
/// 0.25 + 1.1 (1 - light)^1.5, times granulation (0..1, stronger in deeper washes), density
/// variation (blotch, 0..1) and the paper's texture (0..1).
double wash_density(double light, double granulation, double blotch, double paper);

/// The colour of pigment of `colour` at `density` over paper of colour `paper`: Kubelka-Munk-
/// like absorbance a = -log(max(0.9 colour, 0.02)), paper exp(-density a).
glm::dvec3 pigment_colour(const glm::dvec3& colour, double density, const glm::dvec3& paper);

/// A pixel of the neighbourhood a wash's boundary is looked for in: its surface colour target's
/// texel (rgb, a = hit) and its light (grey / 255).
struct WashTexel {
    glm::dvec4 surface{0.0};
    double light = 0;
};

/// How a texel of a wash's neighbourhood ends the wash (wash_ending).
enum class WashEnding {
    None,
    Edge, ///< the wash ends there, at its wobbling edge
    Step, ///< a second wash lies over the first: its wet edge darkens it, it leaves no paper
};

/// How `texel` ends the wash of the pixel `centre` (a hit): Edge for a miss or another colour
/// (a channel off by more than k_wash_tolerance); Step for a step in the light of more than
/// k_wash_light_step (a crease or an occluding contour within one colour); else None.
WashEnding wash_ending(const WashTexel& texel, const WashTexel& centre);

/// The distances (pixels, between centres) from a hit pixel `centre` to the nearest texel
/// within k_wash_radius that ends its wash with an Edge (x) and with a Step (y); k_wash_radius
/// + 1 where there is none. `surface(dx, dy)` gives the WashTexel at that offset, nullopt
/// outside the image (which ends no wash).
template <class Surface>
glm::dvec2 wash_boundary_distances(const WashTexel& centre, Surface&& surface) {
    const int none = (k_wash_radius + 1) * (k_wash_radius + 1);
    int edge = none;
    int light_step = none;
    for (int dy = -k_wash_radius; dy <= k_wash_radius; ++dy) {
        for (int dx = -k_wash_radius; dx <= k_wash_radius; ++dx) {
            const int r2 = dx * dx + dy * dy;
            if (r2 == 0 || r2 > k_wash_radius * k_wash_radius || (r2 >= edge && r2 >= light_step)) {
                continue;
            }
            const std::optional<WashTexel> texel = surface(dx, dy);
            const WashEnding ending = texel ? wash_ending(*texel, centre) : WashEnding::None;
            if (ending == WashEnding::Edge && r2 < edge) {
                edge = r2;
            } else if (ending == WashEnding::Step && r2 < light_step) {
                light_step = r2;
            }
        }
    }
    return glm::dvec2(std::sqrt(static_cast<double>(edge)),
                      std::sqrt(static_cast<double>(light_step)));
}

/// What the wash of one hit pixel is made from.
struct WashPixel {
    /// The pixel's light, grey / 255 of the shaded grey picture.
    double light = 0;
    glm::dvec3 colour{0.0};
    /// Its hit point in object space.
    glm::dvec3 p{0.0};
    /// Its pixel in the image.
    int i = 0;
    int j = 0;
    /// wash_boundary_distances: to the wash's edge (x) and to a step in its light (y).
    glm::dvec2 boundary{0.0};
};

/// The RGB (0..1) of a hit pixel in watercolour: paper where the wash's edge, pulled in by up to
/// k_wobble_pixels, lies within the pixel's distance; else the pigment of wash_density with the
/// wet edge at the nearer of the pulled edge and the step. `unit` is wash_unit, `diagonal` the
/// bbox's.
glm::dvec3 watercolour_pixel(const WashPixel& pixel, double unit, double diagonal,
                             std::uint32_t seed);

} // namespace hf::render
