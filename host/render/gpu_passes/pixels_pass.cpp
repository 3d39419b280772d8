// (c) The pixel pass: one ray per pixel into the pixel target (grey and class, steps, field and
// interval evaluations; the surface texel: normal and t), reading the mega-pixels of the
// dithering styles.

#include "host/render/gpu_passes/passes.hpp"
#include "host/render/gpu_passes/trace_pass.hpp"
#include "host/render/uniforms.hpp"

namespace hf::render::gpu_passes {

std::optional<int> draw_pixels(const Frame& frame, std::string& error) {
    const host::GlFunctions& gl = frame.gl;
    const GpuTargets& targets = frame.targets;
    Uniforms(gl, frame.programs.trace.id()).set("u_pass", k_pass_pixels);
    gl.glBindTextureUnit(0, targets.megapixels->texture());
    gl.glBindTextureUnit(1, targets.tiles->texture());
    gl.glBindTextureUnit(2, targets.tiles->texture(1));
    gl.glBindTextureUnit(3, targets.tiles->texture(2));
    const int draws = draw_resumed(frame, *targets.pixels, k_pixel_state_attachment, error);
    if (draws == 0) {
        return std::nullopt;
    }
    frame.timer.end_pass("pixels");
    return draws;
}

} // namespace hf::render::gpu_passes
