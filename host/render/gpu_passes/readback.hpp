#pragma once
// The GPU renderer's read-back: what a frame's targets hold, folded into a RenderResult.

#include <optional>
#include <string>

#include "host/render/gpu_passes/targets.hpp"
#include "host/render/image.hpp"
#include "host/render/image_region.hpp"
#include "host/render/render_options.hpp"

namespace hf::render::gpu_passes {

/// What the whole picture of `options` has in `region`, read from the targets of the frame just
/// drawn of `window` (render_window(region, options)), as render_cpu gives it for a region: the
/// picture (and its colour when `in_colour`), hit mask, line ink and hit t of its pixels (row 0
/// at the top), the strokes of the blocks it owns (from the mega-pixel texels with the shared
/// stroke rules, as the shader draws them), the silhouette outline of its hit mask in image
/// coordinates, and its counters added to `stats` (the frame's pass times, draws and tape
/// counts), with the times "readback" and "outlines" appended. Returns nullopt and sets `error`
/// when a read-back fails.
std::optional<RenderResult> read_back(const GpuTargets& targets, const RenderOptions& options,
                                      const ImageRegion& region, const ImageRegion& window,
                                      bool in_colour, RenderStats stats, std::string& error);

} // namespace hf::render::gpu_passes
