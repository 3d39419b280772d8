#pragma once
// Mega-pixels (docs/rendering.md, "Pixels and mega-pixels"): one ray through each n x n block's
// centre gives the block's E and stroke direction.
// Shader counterpart: glsl/render/megapixels.glsl.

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
    /// StrokeAnchor::Surface: where the strokes sit relative to the block's stroke centre
    /// (pixels, each axis within +-k_anchor_reach), and the key of the cell the centre ray hit;
    /// (0, 0) and no key otherwise.
    glm::dvec2 anchor{0.0};
    bool has_key = false;
    std::uint32_t key = 0;
    int steps = 0;
};

/// Block width n of a style: 4 for dither4, else 8.
int megapixel_size(Style style);

/// Whether a style reads the mega-pixel pass (dither8, dither4, random, strokes).
bool uses_megapixels(Style style);

/// Number of blocks across `pixels` pixels (the last block may be partial).
int megapixel_count(int pixels, int n);

/// StrokeAnchor::Surface: sets the key and anchor of `block` whose centre ray (image point
/// `point`) hit p: the cell is (cx, cy, cz) = floor((p - box min) / cell + k_cell_phase), key =
/// hash(cx, cy, cz) >> 8, and the anchor is the image point of the cell's centre minus `point`,
/// each axis clamped to +-k_anchor_reach.
void surface_anchor(const RenderSetup& setup, const glm::dvec3& p, glm::dvec2 point,
                    MegaPixel& block);

/// Casts the centre ray of block (bx, by) of size n, image point (n bx + n/2, n by + n/2).
MegaPixel shade_megapixel(hf::Evaluator& f, const RenderSetup& setup, int n, int bx, int by);

} // namespace hf::render
