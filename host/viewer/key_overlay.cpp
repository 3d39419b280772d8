#include "host/viewer/key_overlay.hpp"

#include "host/gl/gl_errors.hpp"
#include "host/viewer/key_overlay_geometry.hpp"
#include "host/viewer/viewer_program.hpp"

namespace hf::viewer {

std::optional<KeyOverlay> KeyOverlay::create(const host::GlFunctions& gl, std::string& error) {
    std::optional<host::GlProgram> program =
        build_viewer_program(gl, "render/overlay.vert", "render/overlay.frag", "overlay", error);
    if (!program) {
        return std::nullopt;
    }
    const OverlayGeometry geometry = key_overlay_geometry(key_help());
    GLuint vertex_array = 0;
    gl.glCreateVertexArrays(1, &vertex_array);
    host::GlVertexArray owned_array(gl, vertex_array);
    GLuint buffer = 0;
    gl.glCreateBuffers(1, &buffer);
    host::GlBuffer owned_buffer(gl, buffer);
    gl.glNamedBufferStorage(
        buffer, static_cast<GLsizeiptr>(geometry.triangles.size() * sizeof(OverlayVertex)),
        geometry.triangles.data(), 0);
    KeyOverlay overlay(gl, std::move(*program), std::move(owned_array), std::move(owned_buffer),
                       static_cast<int>(geometry.triangles.size()), geometry.width,
                       geometry.height);
    if (!host::check_gl_errors(gl, "creating the key overlay", error)) {
        return std::nullopt;
    }
    return overlay;
}

int KeyOverlay::scale_for(int width, int height) const {
    const bool fits = 2 * panel_width_ + k_overlay_inset <= static_cast<float>(width) &&
                      2 * panel_height_ + k_overlay_inset <= static_cast<float>(height);
    return fits ? 2 : 1;
}

void KeyOverlay::draw(int width, int height) const {
    const GLuint program = program_.id();
    gl_->glProgramUniform2f(program, gl_->glGetUniformLocation(program, "u_origin"),
                            static_cast<float>(k_overlay_inset),
                            static_cast<float>(k_overlay_inset));
    gl_->glProgramUniform1f(program, gl_->glGetUniformLocation(program, "u_scale"),
                            static_cast<float>(scale_for(width, height)));
    gl_->glProgramUniform2f(program, gl_->glGetUniformLocation(program, "u_target_size"),
                            static_cast<float>(width), static_cast<float>(height));
    gl_->glDisable(GL_BLEND);
    gl_->glUseProgram(program);
    gl_->glBindVertexArray(vertex_array_.id());
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, vertices_.id());
    gl_->glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    gl_->glBindVertexArray(0);
    gl_->glUseProgram(0);
}

} // namespace hf::viewer
