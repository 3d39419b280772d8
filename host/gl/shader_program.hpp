#pragma once
// Compiling and linking GLSL, with the driver's info log returned as text.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "host/gl/gl_object.hpp"

namespace hf::host {

/// One stage of a program: its type (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, ...) and its source
/// as pieces that are concatenated in order (a "#version" line, a model, a main).
struct ShaderStage {
    GLenum type = GL_FRAGMENT_SHADER;
    std::vector<std::string_view> parts;
};

/// The info log of a shader or program object ("" when empty).
std::string shader_info_log(const GlFunctions& gl, GLuint shader);
std::string program_info_log(const GlFunctions& gl, GLuint program);

/// Compiles one stage. On failure returns nullopt and sets `error` to
/// "<stage> shader did not compile:\n<info log>".
std::optional<GlShader> compile_shader(const GlFunctions& gl, const ShaderStage& stage,
                                       std::string& error);

/// Compiles every stage and links them into a program. On failure returns nullopt and sets
/// `error` to the failing stage's message (see compile_shader) or
/// "program did not link:\n<info log>".
std::optional<GlProgram> build_program(const GlFunctions& gl, std::span<const ShaderStage> stages,
                                       std::string& error);

} // namespace hf::host
