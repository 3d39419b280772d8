// The trace program's draws that continue the rays llvmpipe's loop limit cut short.

#include <algorithm>

#include "host/render/gpu_passes/passes.hpp"
#include "host/render/gpu_passes/texels.hpp"
#include "host/render/uniforms.hpp"

namespace hf::render::gpu_passes {

namespace {

// Resumed draws at most per pass and frame. Each gives every ray still searching a fresh loop
// count; a draw that gets no ray further (a single evaluation beyond the limit) ends them. The
// dense scan of the tiger (4097 grid points at most) took 18 at 64x64.
constexpr int k_max_resumed_draws = 256;

} // namespace

std::optional<int> draw_resumed(const Frame& frame, int pass, const host::FloatTarget& target,
                                int state_attachment, const char* name, std::string& error) {
    const host::GlFunctions& gl = frame.gl;
    GpuTargets& targets = frame.targets;
    const Uniforms trace(gl, frame.programs.trace.id());
    trace.set("u_pass", pass);
    const RayProgress none;
    RayProgress progress;
    int resumed = 0;
    for (; resumed <= k_max_resumed_draws; ++resumed) {
        if (resumed > 0) {
            if (!targets.resume) {
                targets.resume =
                    host::FloatTarget::create(gl, targets.pixels->width(), targets.pixels->height(),
                                              k_pixel_channels, error, 2);
                if (!targets.resume) {
                    error = "cannot make the target of the resumed draws: " + error;
                    return std::nullopt;
                }
            }
            // The rays cut short go on from their texels (trace.frag reads the copies on units 2
            // and 3; the others discard, keeping their texels).
            gl.glBindTextureUnit(2, targets.resume->texture(0));
            gl.glBindTextureUnit(3, targets.resume->texture(1));
            const int attachments[] = {0, state_attachment};
            for (int unit = 0; unit < 2; ++unit) {
                gl.glCopyImageSubData(target.texture(attachments[unit]), GL_TEXTURE_2D, 0, 0, 0, 0,
                                      targets.resume->texture(unit), GL_TEXTURE_2D, 0, 0, 0, 0,
                                      target.width(), target.height(), 1);
            }
        }
        trace.set("u_resume", resumed > 0 ? 1 : 0);
        gl.glNamedBufferSubData(frame.ray_progress, 0, sizeof(none), &none);
        draw_fullscreen(gl, frame.programs.trace.id(), target);
        if (frame.options.marching == Marching::Lipschitz) {
            break; // the Lipschitz stepping is not resumed
        }
        gl.glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        gl.glGetNamedBufferSubData(frame.ray_progress, 0, sizeof(progress), &progress);
        if (progress.cut_short_rays == 0 || (resumed > 0 && progress.advanced_rays == 0)) {
            break;
        }
    }
    trace.set("u_resume", 0);
    frame.timer.end_pass(name);
    return std::min(resumed, k_max_resumed_draws) + 1;
}

} // namespace hf::render::gpu_passes
