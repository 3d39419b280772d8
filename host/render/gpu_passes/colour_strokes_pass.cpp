// (d') The colour strokes of colour-pencil and brush (docs/rendering.md, "Colour styles"): the
// stroke quads again, each in its pencil's colour, the per-channel minimum of their ink
// (colour_stroke.frag) into the colour ink target.

#include "host/cpu_reference/colour_strokes.hpp"
#include "host/render/gpu_passes/passes.hpp"

namespace hf::render::gpu_passes {

void draw_colour_strokes(const Frame& frame) {
    if (!draws_colour_strokes(frame.picture_options.style)) {
        return;
    }
    const GpuTargets& targets = frame.targets;
    const float paper[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    frame.gl.glClearNamedFramebufferfv(targets.colour_ink->framebuffer(), GL_COLOR, 0, paper);
    frame.gl.glBindTextureUnit(3, targets.surface_colour->texture());
    draw_strokes(frame, frame.programs.colour_strokes.id(), *targets.colour_ink);
    frame.timer.end_pass("colour strokes");
}

} // namespace hf::render::gpu_passes
