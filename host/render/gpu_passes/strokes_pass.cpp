// (d) The stroke pass (style strokes): instanced quads, up to k_max_block_strokes per block,
// inked with GL_MIN blending into the ink target; and the quads' draw the colour strokes share.

#include "host/render/gpu_passes/passes.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render::gpu_passes {

void draw_strokes(const Frame& frame, GLuint program, const host::FloatTarget& target) {
    const host::GlFunctions& gl = frame.gl;
    const host::FloatTarget& megapixels = *frame.targets.megapixels;
    target.bind();
    gl.glEnable(GL_BLEND);
    gl.glBlendEquation(GL_MIN);
    gl.glUseProgram(program);
    gl.glBindTextureUnit(0, megapixels.texture());
    gl.glBindTextureUnit(1, megapixels.texture(1));
    gl.glBindTextureUnit(2, megapixels.texture(2));
    gl.glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4,
                             megapixels.width() * megapixels.height() * k_max_block_strokes);
    gl.glDisable(GL_BLEND);
}

void draw_grey_strokes(const Frame& frame) {
    // The darkest ink wins; the composite reads the ink of every style.
    const float white = 1.0f;
    frame.gl.glClearNamedFramebufferfv(frame.targets.ink->framebuffer(), GL_COLOR, 0, &white);
    if (frame.options.style != Style::Strokes) {
        return;
    }
    draw_strokes(frame, frame.programs.strokes.id(), *frame.targets.ink);
    frame.timer.end_pass("strokes");
}

} // namespace hf::render::gpu_passes
