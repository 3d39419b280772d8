#pragma once
// Colour output (docs/rendering.md, "Colour"): a model whose object has an attribute array s is
// drawn in the colour s[1..3] of the surface each pixel shows. The grey styles' picture is made
// as before; this last step turns each pixel's grey into RGB over its surface's colour. GLSL
// twin: glsl/render/colour.frag.

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// The share of the surface's colour that ink is drawn in (a darker shade of it).
inline constexpr double k_ink_shade = 0.45;

/// Whether the model's object has an attribute array s (its pictures are then in colour).
bool model_has_colour(const CompileResult& model);

/// The colour of a surface whose attributes are `s`: s[1], s[2], s[3] clamped to [0, 1]; 0 for
/// an element s does not have or that is NaN.
glm::dvec3 surface_colour(std::span<const double> s);

/// The RGB (0..1) of a pixel whose grey picture has `grey` (0..255) over a surface of colour
/// `colour`: for the shaded style the colour lit as the grey says (grey / 255 times it); for
/// every other style white paper with the ink in k_ink_shade times the colour, mixed as the grey
/// mixes black and white.
glm::dvec3 pixel_colour(Style style, int grey, const glm::dvec3& colour);

/// A channel 0..1 as a byte: round(255 v), clamped.
std::uint8_t colour_byte(double v);

} // namespace hf::render
