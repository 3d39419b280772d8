// The surface colour pass of a picture in colour: the RGB and hit of every pixel's surface
// (surface_colour.frag), which the colour strokes and the colour pass read.

#include "host/render/gpu_passes/passes.hpp"

namespace hf::render::gpu_passes {

void draw_surface_colour(const Frame& frame) {
    if (!frame.in_colour) {
        return;
    }
    frame.gl.glBindTextureUnit(0, frame.targets.pixels->texture(1));
    draw_fullscreen(frame.gl, frame.programs.surface_colour.id(), *frame.targets.surface_colour);
    frame.timer.end_pass("surface colour");
}

} // namespace hf::render::gpu_passes
