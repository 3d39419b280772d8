// (f) The composite pass: the final grey of every pixel (composite.frag) into the image target,
// from the pixel texels, the stroke ink and the line mask.

#include "host/render/gpu_passes/passes.hpp"

namespace hf::render::gpu_passes {

void draw_composite(const Frame& frame) {
    const GpuTargets& targets = frame.targets;
    frame.gl.glBindTextureUnit(0, targets.pixels->texture());
    frame.gl.glBindTextureUnit(1, targets.ink->texture());
    frame.gl.glBindTextureUnit(2, targets.line_mask->texture());
    draw_fullscreen(frame.gl, frame.programs.composite.id(), *targets.image);
    frame.timer.end_pass("composite");
}

} // namespace hf::render::gpu_passes
