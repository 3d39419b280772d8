#pragma once
// A rendered picture and what it cost.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "host/render/brush.hpp"

namespace hf::render {

/// 8-bit grey image, row 0 at the top (as written to the PNG).
struct GreyImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; ///< width * height values

    std::size_t pixel_count() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }

    std::uint8_t at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
};

/// 8-bit RGB image, row 0 at the top: R, G, B per pixel (a picture in colour).
struct ColourImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb; ///< 3 * width * height values

    std::size_t pixel_count() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
};

/// One pencil stroke in pixel coordinates (x right, y down from the top-left corner).
struct StrokeSegment {
    glm::dvec2 from;
    glm::dvec2 to;
    double grey = 0; ///< 0 black .. 1 white
    /// The mega-pixel (bx, by) the stroke belongs to.
    int block_x = 0;
    int block_y = 0;
    /// The colour stroke styles (colour-pencil, brush): the pencil it is drawn with (RGB 0..1,
    /// pencil_colour.hpp), pressed with 1 - grey; unset in the grey styles.
    std::optional<glm::dvec3> pencil;
    /// The brush: the stroke's shape (brush.hpp); unset for a pencil.
    std::optional<BrushShape> brush;
};

/// Counters of one render (--stats).
struct RenderStats {
    long long pixels = 0;
    long long hits = 0;
    /// Rays cast (pixel and block centre rays) and their steps together: mean_steps is
    /// total_steps / rays (0 without rays).
    long long rays = 0;
    long long total_steps = 0;
    double mean_steps = 0;
    long long max_steps = 0;
    /// Evaluations of f at points (marching, bisections, gradients) and over boxes (the
    /// interval marching and its tile pass).
    long long field_evaluations = 0;
    long long interval_evaluations = 0;
    /// Pixel rays whose search the GPU driver ended early (llvmpipe ends the loops of a shader
    /// invocation after 65535 iterations of all of them together): their hit is not known.
    /// Always 0 on the CPU.
    long long cut_short = 0;
    /// Draws of the pixel pass: 1, and one more per round of continuing the rays that were cut
    /// short (gpu_passes/resumed_draws.cpp). Always 1 on the CPU.
    int pixel_draws = 1;
    /// Draws of the mega-pixel pass, likewise (GPU; 0 for the styles without mega-pixels and
    /// on the CPU).
    int megapixel_draws = 0;
    /// The field's evaluation ("glsl" or "tape", RenderOptions::evaluation); with the tape, its
    /// instructions and the instructions of the per-tile tapes summed over the tiles and the
    /// tiles (their mean is what a tile's rays evaluate).
    std::string evaluation = "glsl";
    long long tape_instructions = 0;
    long long tile_tape_instructions = 0;
    long long tape_tiles = 0;
    /// Milliseconds per pass, in pass order ("tiles", "megapixels", "pixels", "strokes",
    /// "readback", ...).
    std::vector<std::pair<std::string, double>> pass_ms;
};

/// Adds the counters of `part`, the render of one region of a tiling, to `total` (the
/// timings pass by pass, the draws as the most of any region), so that the counters of every
/// region together are the whole picture's.
void add_region_stats(RenderStats& total, const RenderStats& part);

/// The GL a GPU render ran on, as the driver names it (glGetString); all empty on the CPU.
struct GlUsed {
    /// How the context was made: "EGL, device platform (device 0)", "OSMesa".
    std::string backend;
    std::string vendor;
    std::string renderer;
    std::string version;
    /// A sentence when the render ran in software although EGL offered a hardware device
    /// (host::GlContext::software_fallback); empty otherwise.
    std::string software_fallback;
};

/// The output of a render: the picture, the strokes and the line ink (for --svg), the
/// silhouette outline polylines in pixel coordinates (the line tests measure against them), the
/// counters and the GL it ran on.
struct RenderResult {
    GreyImage image;
    std::vector<StrokeSegment> strokes;
    std::vector<std::vector<glm::dvec2>> outlines;
    /// Ray parameter t of each pixel's hit (row-major, as the image), -1 for a miss: with the
    /// camera, the point every pixel shows.
    std::vector<float> hit_t;
    /// 1 where the pixel's ray hit the solid (row-major, as the image).
    std::vector<std::uint8_t> hit_mask;
    /// 1 where the picture's lines inked the pixel black (row-major, as the image): the line
    /// pass's line pixels (--lines contour), or the silhouette pixels (--lines paper); none in
    /// the shaded style. --svg draws them as pen paths (line_paths.hpp).
    std::vector<std::uint8_t> line_ink;
    /// For a model whose object has s: the picture in colour, R, G, B per pixel (row-major, as
    /// the image; colour.hpp); empty for the others, whose picture is `image` alone.
    std::vector<std::uint8_t> colour;
    RenderStats stats;
    GlUsed gl;
};

} // namespace hf::render
