// (a) The tile pass of interval marching: the bound of every k_tile_size x k_tile_size tile of
// pixels into the tile target (depth, empty, interval evaluations).

#include "host/render/gpu_passes/passes.hpp"
#include "host/render/gpu_passes/trace_pass.hpp"
#include "host/render/uniforms.hpp"

namespace hf::render::gpu_passes {

void draw_tiles(const Frame& frame) {
    const host::GlFunctions& gl = frame.gl;
    const GpuTargets& targets = frame.targets;
    // Units 2 and 3 hold a resumed draw's input (the resume target, draw_resumed); the other
    // draws of the trace program have RGBA32F textures bound there too (the variant,
    // trace_pass.hpp): attachments of a target the pass does not draw to, which it does not read.
    gl.glBindTextureUnit(2, targets.pixels->texture(1));
    gl.glBindTextureUnit(3, targets.pixels->texture(2));
    if (frame.options.marching != Marching::Interval) {
        return;
    }
    Uniforms(gl, frame.programs.trace.id()).set("u_pass", k_pass_tiles);
    gl.glBindTextureUnit(0, targets.pixels->texture());
    gl.glBindTextureUnit(1, targets.megapixels->texture());
    draw_fullscreen(gl, frame.programs.trace.id(), *targets.tiles);
    frame.timer.end_pass("tiles");
}

} // namespace hf::render::gpu_passes
