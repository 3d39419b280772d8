#pragma once
// The colour stroke styles (colour-pencil, brush; docs/rendering.md, "Colour styles"): the local
// colour a stroke and a line take from the window's surface colours, the strokes' colours and
// brush shapes, their ink on a pixel and the colour of a pixel. Shader counterparts:
// glsl/render/colour_strokes.glsl, stroke.vert and colour_stroke.frag.

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "host/cpu_reference/strokes.hpp"
#include "host/render/image_region.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Side of the neighbourhood a line pixel off the surface looks for a colour in.
inline constexpr int k_line_colour_reach = 2;

/// Whether a style draws its strokes in colour (colour-pencil, brush).
constexpr bool draws_colour_strokes(Style style) {
    return style == Style::ColourPencil || style == Style::Brush;
}

/// RenderOptions::colour clamped to [0, 1]: the colour where the surface gives none.
glm::dvec3 uniform_colour(const RenderOptions& options);

/// The surface colours of a render window, as the GPU's surface colour target holds them: RGB
/// and a = 1 on a hit, all 0 on a miss, row-major over `window` of a width x height image.
struct ColourWindow {
    ImageRegion window;
    glm::ivec2 image_size{0, 0};
    std::vector<glm::dvec4> texels;

    /// The texel of image pixel `pixel`, clamped into the window (never needed for the pixels and
    /// strokes a window is drawn for: window_margin).
    const glm::dvec4& at(glm::ivec2 pixel) const;
};

/// The local colour of a stroke of block (bx, by) with midpoint `mid`: the surface colour of its
/// midpoint's pixel (stroke_colour_pixel), else where that is a miss the block centre's pixel
/// (8 bx + 4, 8 by + 4) clamped into the image, else `fallback` (--colour).
glm::dvec3 stroke_local_colour(const ColourWindow& colours, glm::dvec2 mid, int bx, int by,
                               const glm::dvec3& fallback);

/// The local colour of the line pixel at image pixel `pixel`: its own surface colour, else the
/// first hit of its 5 x 5 neighbourhood (rows top to bottom, each left to right; pixels outside
/// the window skipped), else `fallback`.
glm::dvec3 line_local_colour(const ColourWindow& colours, glm::ivec2 pixel,
                             const glm::dvec3& fallback);

/// The strokes style's strokes of block (bx, by) of a model in colour, for --svg: block_strokes,
/// each with the pencil its pixels are inked in (colour.hpp's k_ink_shade times
/// stroke_local_colour, so that its stroke_rgb is the PNG's pixel_colour of its grey).
BlockStrokes tinted_block_strokes(const MegaPixel& block, int bx, int by,
                                  const RenderOptions& options, const ColourWindow& colours);

/// The colour strokes of block (bx, by) of a picture of `options` (a colour stroke style):
/// block_strokes of the grey pass's options, k_brush_length times as long for the brush, each
/// with its pencil (pencil_colour of stroke_local_colour) and for the brush its shape.
BlockStrokes colour_block_strokes(const MegaPixel& block, int bx, int by,
                                  const RenderOptions& options, const ColourWindow& colours);

/// The ink (RGB 0..1) of the colour strokes of the blocks around pixel (i, j) of the image that
/// cover its centre (a pencil's within k_stroke_half_width, a brush's by brush_covers), the
/// per-channel minimum of their stroke_rgb; 1 where none does. `reach` is the farthest a stroke
/// covers from its block's centre (stroke_reach, brush_reach). Blocks outside `grid` count as
/// having none (stroke_ink).
glm::dvec3 colour_stroke_ink(int i, int j, const StrokeGrid& grid, double reach);

/// The colour of a pixel of a colour stroke style: a line pixel in the contour shade of
/// `line_local` (line_local_colour); else a pixel off the surface white paper; else the strokes'
/// ink over it, on the paper's tooth for the colour pencil (the brush's paint covers the grain).
glm::dvec3 colour_strokes_pixel(bool brush, bool hit, bool line, const glm::dvec3& ink,
                                const glm::dvec3& line_local, glm::ivec2 pixel, std::uint32_t seed);

} // namespace hf::render
