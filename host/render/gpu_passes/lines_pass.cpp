// (e) The line pass (--lines contour): the line mask from the pixel pass's surface texels.

#include "host/render/gpu_passes/passes.hpp"

namespace hf::render::gpu_passes {

void draw_lines(const Frame& frame) {
    if (frame.options.lines != Lines::Contour) {
        return;
    }
    const host::GlFunctions& gl = frame.gl;
    const GpuTargets& targets = frame.targets;
    const std::vector<host::GlProgram>& stages = frame.programs.line_stages;
    // Three draws, one program each: each pixel's edge flags, then which 8x8 tiles hold any
    // (lines.frag), then the line mask, whose pixels skip the search of their neighbourhood
    // where no tile within reach has flags.
    gl.glBindTextureUnit(0, targets.pixels->texture(1));
    draw_fullscreen(gl, stages[k_line_stage_flags].id(), *targets.edge_flags);
    gl.glBindTextureUnit(1, targets.edge_flags->texture());
    draw_fullscreen(gl, stages[k_line_stage_flag_tiles].id(), *targets.flag_tiles);
    gl.glBindTextureUnit(2, targets.flag_tiles->texture());
    draw_fullscreen(gl, stages[k_line_stage_mask].id(), *targets.line_mask);
    frame.timer.end_pass("lines");
}

} // namespace hf::render::gpu_passes
