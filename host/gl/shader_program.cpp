#include "host/gl/shader_program.hpp"

namespace hf::host {
namespace {

const char* stage_name(GLenum type) {
    switch (type) {
    case GL_VERTEX_SHADER:
        return "vertex";
    case GL_FRAGMENT_SHADER:
        return "fragment";
    case GL_COMPUTE_SHADER:
        return "compute";
    case GL_GEOMETRY_SHADER:
        return "geometry";
    default:
        return "unknown";
    }
}

} // namespace

std::string shader_info_log(const GlFunctions& gl, GLuint shader) {
    GLint length = 0;
    gl.glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    if (length <= 1) {
        return "";
    }
    std::string log(static_cast<std::size_t>(length), '\0');
    GLsizei written = 0;
    gl.glGetShaderInfoLog(shader, length, &written, log.data());
    log.resize(static_cast<std::size_t>(written));
    return log;
}

std::string program_info_log(const GlFunctions& gl, GLuint program) {
    GLint length = 0;
    gl.glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    if (length <= 1) {
        return "";
    }
    std::string log(static_cast<std::size_t>(length), '\0');
    GLsizei written = 0;
    gl.glGetProgramInfoLog(program, length, &written, log.data());
    log.resize(static_cast<std::size_t>(written));
    return log;
}

std::optional<GlShader> compile_shader(const GlFunctions& gl, const ShaderStage& stage,
                                       std::string& error) {
    GlShader shader(gl, gl.glCreateShader(stage.type));
    if (shader.id() == 0) {
        error = std::string(stage_name(stage.type)) + " shader could not be created";
        return std::nullopt;
    }
    std::vector<const GLchar*> texts;
    std::vector<GLint> lengths;
    for (std::string_view part : stage.parts) {
        texts.push_back(part.data());
        lengths.push_back(static_cast<GLint>(part.size()));
    }
    gl.glShaderSource(shader.id(), static_cast<GLsizei>(texts.size()), texts.data(),
                      lengths.data());
    gl.glCompileShader(shader.id());
    GLint compiled = GL_FALSE;
    gl.glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        error = std::string(stage_name(stage.type)) + " shader did not compile:\n" +
                shader_info_log(gl, shader.id());
        return std::nullopt;
    }
    return shader;
}

std::optional<GlProgram> build_program(const GlFunctions& gl, std::span<const ShaderStage> stages,
                                       std::string& error) {
    std::vector<GlShader> shaders;
    for (const ShaderStage& stage : stages) {
        std::optional<GlShader> shader = compile_shader(gl, stage, error);
        if (!shader) {
            return std::nullopt;
        }
        shaders.push_back(std::move(*shader));
    }
    GlProgram program(gl, gl.glCreateProgram());
    if (program.id() == 0) {
        error = "program could not be created";
        return std::nullopt;
    }
    for (const GlShader& shader : shaders) {
        gl.glAttachShader(program.id(), shader.id());
    }
    gl.glLinkProgram(program.id());
    for (const GlShader& shader : shaders) {
        gl.glDetachShader(program.id(), shader.id());
    }
    GLint linked = GL_FALSE;
    gl.glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
        error = "program did not link:\n" + program_info_log(gl, program.id());
        return std::nullopt;
    }
    return program;
}

} // namespace hf::host
