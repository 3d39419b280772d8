// (b) The mega-pixel pass (styles dither8, dither4, random, strokes): one ray per n x n block
// centre into the mega-pixel target, starting from the tiles' bounds.

#include "host/cpu_reference/megapixels.hpp"
#include "host/render/gpu_passes/passes.hpp"
#include "host/render/gpu_passes/trace_pass.hpp"

namespace hf::render::gpu_passes {

std::optional<int> draw_megapixels(const Frame& frame, std::string& error) {
    const host::GlFunctions& gl = frame.gl;
    const GpuTargets& targets = frame.targets;
    gl.glBindTextureUnit(1, targets.tiles->texture());
    if (!uses_megapixels(frame.options.style)) {
        return 0;
    }
    gl.glBindTextureUnit(0, targets.pixels->texture());
    return draw_resumed(frame, k_pass_megapixels, *targets.megapixels, k_megapixel_state_attachment,
                        "megapixels", error);
}

} // namespace hf::render::gpu_passes
