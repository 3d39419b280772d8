#pragma once
// Mega-pixels (docs/rendering.md, "Pixels and mega-pixels"): one ray through each n x n block's
// centre gives the block's E and stroke direction.
// Shader counterpart: glsl/render/megapixels.glsl.

#include <array>
#include <cstdint>

#include <glm/vec2.hpp>

#include "hf2glsl/evaluator.hpp"
#include "host/cpu_reference/shading.hpp"

namespace hf::render {

/// What a block's centre ray found.
struct MegaPixel {
    /// The centre ray hit the surface (a miss or a cut hit leaves the block without one).
    bool has_centre = false;
    double e = 0;
    /// Unit screen stroke direction (x right, y down).
    glm::dvec2 direction{1.0, 0.0};
    /// StrokeAnchor::Surface: image points of the (up to 3) surface particles the block owns,
    /// lowest rank first, and how many (0 to 3); none otherwise.
    std::array<glm::dvec2, 3> particles{};
    int particle_count = 0;
    int steps = 0;
    int intervals = 0;
};

/// Block width n of a style: 4 for dither4, else 8.
int megapixel_size(Style style);

/// Whether a style reads the mega-pixel pass (dither8, dither4, random, strokes).
bool uses_megapixels(Style style);

/// Number of blocks across `pixels` pixels (the last block may be partial).
int megapixel_count(int pixels, int n);

/// StrokeAnchor::Surface: the particles of block (bx, by) (8x8) whose centre ray hit p with
/// unit outward normal n along v (docs/rendering.md, "Strokes"): every cell of side
/// particle_size_ holds one particle at a hashed point; those within half a cell of the tangent
/// plane at p, moved onto it, whose image point lies in the block, are the block's; it keeps
/// the 3 of lowest rank.
void select_particles(const RenderSetup& setup, const glm::dvec3& p, const glm::dvec3& n,
                      const glm::dvec3& v, int bx, int by, MegaPixel& block);

/// Casts the centre ray of block (bx, by) of size n, image point (n bx + n/2, n by + n/2);
/// `tile` is the tile bound of that point (trace_ray).
MegaPixel shade_megapixel(hf::Evaluator& f, const RenderSetup& setup, int n, int bx, int by,
                          const TileBound* tile = nullptr);

} // namespace hf::render
