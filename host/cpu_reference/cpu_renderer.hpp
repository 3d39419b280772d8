#pragma once
// The CPU reference renderer: the same picture as the shaders, from the CPU evaluator, written
// with GLM to read like glsl/render/. It proves the shaders right and is the speed baseline.

#include "hf2glsl/compile.hpp"
#include "host/render/image.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Renders `model` (a successful compile) with `options` on `threads` threads (0: one per
/// core). Deterministic: the result does not depend on the thread count.
/// Passes, in order (each listed in stats.pass_ms when it ran): "tiles" (the tile bounds of
/// the interval marching), "megapixels" (block centre rays; dither, random and strokes styles),
/// "pixels", "strokes" (strokes style), "outlines".
/// stats.mean_steps / max_steps are over every ray cast (pixel and block centre rays; a ray
/// that misses the bbox counts 0); stats.field_evaluations also counts gradients, and
/// stats.interval_evaluations the interval evaluations of the rays and the tiles.
/// Throws std::invalid_argument when `model` is not a successful compile or the image size is
/// not positive.
RenderResult render_cpu(const CompileResult& model, const RenderOptions& options, int threads = 0);

} // namespace hf::render
