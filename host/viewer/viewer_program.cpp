#include "host/viewer/viewer_program.hpp"

#include <stdexcept>

#include "hf2glsl/glsl_sources.hpp"
#include "host/gl/shader_program.hpp"

namespace hf::viewer {

std::optional<host::GlProgram> build_viewer_program(const host::GlFunctions& gl,
                                                    const char* vertex_file,
                                                    const char* fragment_file,
                                                    const std::string& what, std::string& error) {
    std::string vertex_text;
    std::string fragment_text;
    try {
        vertex_text = glsl_source(vertex_file);
        fragment_text = glsl_source(fragment_file);
    } catch (const std::runtime_error& e) {
        error = "the viewer's " + what + " shaders are missing: " + e.what();
        return std::nullopt;
    }
    const host::ShaderStage stages[] = {{GL_VERTEX_SHADER, {vertex_text}},
                                        {GL_FRAGMENT_SHADER, {fragment_text}}};
    std::optional<host::GlProgram> program = host::build_program(gl, stages, error);
    if (!program) {
        error = "the " + what + " shaders did not build: " + error;
    }
    return program;
}

} // namespace hf::viewer
