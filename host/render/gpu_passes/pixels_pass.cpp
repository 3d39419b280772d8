// (c) The pixel pass: one ray per pixel into the pixel target (grey and class, steps, field and
// interval evaluations; the surface texel: normal and t), reading the mega-pixels of the
// dithering styles.

#include "host/render/gpu_passes/passes.hpp"
#include "host/render/gpu_passes/trace_pass.hpp"

namespace hf::render::gpu_passes {

std::optional<int> draw_pixels(const Frame& frame, std::string& error) {
    const host::GlFunctions& gl = frame.gl;
    const GpuTargets& targets = frame.targets;
    gl.glBindTextureUnit(0, targets.megapixels->texture());
    gl.glBindTextureUnit(1, targets.tiles->texture());
    gl.glBindTextureUnit(2, targets.tiles->texture(1));
    gl.glBindTextureUnit(3, targets.tiles->texture(2));
    return draw_resumed(frame, k_pass_pixels, *targets.pixels, k_pixel_state_attachment, "pixels",
                        error);
}

} // namespace hf::render::gpu_passes
