// (g) The colour pass, for a model with s or a colour style: the grey picture over the colour of
// each pixel's surface (colour.frag) into the colour target.

#include "host/render/gpu_passes/passes.hpp"

namespace hf::render::gpu_passes {

void draw_colour(const Frame& frame) {
    if (!frame.in_colour) {
        return;
    }
    const host::GlFunctions& gl = frame.gl;
    const GpuTargets& targets = frame.targets;
    gl.glBindTextureUnit(0, targets.image->texture());
    gl.glBindTextureUnit(1, targets.surface_colour->texture());
    gl.glBindTextureUnit(2, targets.pixels->texture(1));
    gl.glBindTextureUnit(3, targets.colour_ink->texture());
    gl.glBindTextureUnit(4, targets.line_mask->texture());
    gl.glBindTextureUnit(5, targets.pixels->texture());
    draw_fullscreen(gl, frame.programs.colour.id(), *targets.colour);
    frame.timer.end_pass("colour");
}

} // namespace hf::render::gpu_passes
