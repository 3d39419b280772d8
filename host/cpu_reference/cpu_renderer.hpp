#pragma once
// The CPU reference renderer: the same picture as the shaders, from the CPU evaluator, written
// with GLM to read like glsl/render/. It proves the shaders right and is the speed baseline.

#include "hf2glsl/compile.hpp"
#include "host/cpu_reference/evaluation_choice.hpp"
#include "host/render/image.hpp"
#include "host/render/image_region.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Renders the whole image of `options`: render_cpu(model, options, whole_image(options),
/// threads).
RenderResult render_cpu(const CompileResult& model, const RenderOptions& options, int threads = 0);

/// Renders `region` of the image of `options` from `model` (a successful compile) on `threads`
/// threads (0: one per core): every value is what the whole render has there, byte for byte.
/// The passes draw render_window(region, options) only, at the whole image's pixel, block and
/// tile coordinates, so memory grows with the window, not the image. Deterministic: the result
/// does not depend on the thread count.
/// The field: options.evaluation (Automatic: the model's tape where it has one, else the tree;
/// Tape; Tree); on the tape, the marching of the interval and dense methods evaluates the tape
/// of the ray's 16-pixel tile (TileFocus), the normals and colours the whole tape.
/// Passes, in order (each listed in stats.pass_ms when it ran): "tapes" (the lowering and the
/// tile tapes; on the tape only), "tiles" (the tile bounds of
/// the interval marching), "megapixels" (block centre rays; dither, random and strokes styles),
/// "pixels", "lines" (--lines contour), "strokes" (strokes style), "outlines".
/// The result (the GPU renderer's region render gives the same):
/// - image, hit_mask, line_ink, hit_t: region.width x region.height, the region's pixels,
///   row-major;
/// - strokes: those of the blocks the region owns (owns_cell(region, n, bx, by)), in the whole
///   image's pixel coordinates, blocks in row-major order of the block grid, each block's
///   strokes in their order k;
/// - outlines: trace_outlines of the region's hit mask, moved by (region.x, region.y) into the
///   whole image's pixel coordinates;
/// - stats: pixels and hits of the region; rays, total_steps, max_steps, mean_steps
///   (total_steps / rays), field_evaluations and interval_evaluations over the pixel rays of
///   the region's pixels, the centre rays of the blocks it owns and the tile pass's tiles it
///   owns (owns_cell(region, k_tile_size, tx, ty)), so that add_region_stats over the regions
///   of a tiling gives the whole render's counters (pass_ms aside). A ray that misses the bbox
///   counts with 0 steps; field_evaluations also counts gradients, and interval_evaluations
///   the interval evaluations of the rays and the tiles.
/// Throws std::invalid_argument when `model` is not a successful compile, the image size is
/// not positive, `region` is empty or not inside the image or options.evaluation is Glsl, and
/// std::runtime_error (the reason in a sentence) when it is Tape and the model has no tape.
RenderResult render_cpu(const CompileResult& model, const RenderOptions& options,
                        const ImageRegion& region, int threads = 0);

/// render_cpu on `field` (prepare_cpu_field(model, options), made once for the regions of one
/// picture: the lowering and the timed choice are not repeated per region); options.evaluation
/// is not read.
RenderResult render_cpu(const CompileResult& model, const CpuField& field,
                        const RenderOptions& options, const ImageRegion& region, int threads = 0);

} // namespace hf::render
