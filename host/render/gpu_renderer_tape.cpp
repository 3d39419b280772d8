// GpuRenderer::create_from_tape: the renderer on the tape interpreter (docs/tape.md), apart from
// gpu_renderer.cpp, which only binds the tape's buffer.

#include <algorithm>
#include <stdexcept>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/glsl_emitter.hpp"
#include "hf2glsl/tape/gpu_tape.hpp"
#include "hf2glsl/tape/interpreter_glsl.hpp"
#include "host/gl/tape_buffer.hpp"
#include "host/render/gpu_renderer.hpp"

namespace hf::render {

std::optional<GpuRenderer> GpuRenderer::create_from_tape(const host::GlFunctions& gl,
                                                         const CompileResult& model,
                                                         const tape::Tape& tape,
                                                         std::string& error) {
    if (!model.ok || !model.program) {
        error = "the GPU renderer needs a model that compiled";
        return std::nullopt;
    }
    const std::optional<tape::GpuTape> words = tape::encode_for_gpu(tape, error);
    if (!words) {
        return std::nullopt;
    }
    const CheckedProgram& program = *model.program;
    const Object& main = program.program.objects[static_cast<std::size_t>(program.main_object)];
    tape::InterpreterOptions options;
    options.op_groups = words->op_groups;
    CompileResult interpreted = model;
    try {
        interpreted.glsl = tape::interpreter_glsl(main.has_s ? main.s_length : 0, options);
    } catch (const std::runtime_error& e) {
        error = std::string("the renderer's shaders are missing: ") + e.what();
        return std::nullopt;
    }
    // No line of the interpreter comes from the model.
    interpreted.glsl_line_offsets.assign(
        static_cast<std::size_t>(
            std::count(interpreted.glsl.begin(), interpreted.glsl.end(), '\n')),
        k_no_source_offset);
    std::optional<GpuRenderer> renderer = create(gl, interpreted, error);
    if (renderer) {
        renderer->tape_buffer_ = host::create_tape_buffer(gl, words->words);
    }
    return renderer;
}

} // namespace hf::render
