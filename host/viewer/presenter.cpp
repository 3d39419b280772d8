#include "host/viewer/presenter.hpp"

#include <algorithm>
#include <cmath>

#include "host/gl/float_target.hpp"
#include "host/gl/gl_errors.hpp"
#include "host/viewer/viewer_program.hpp"

namespace hf::viewer {

std::optional<Presenter> Presenter::create(const host::GlFunctions& gl, std::string& error) {
    std::optional<host::GlProgram> program =
        build_viewer_program(gl, "render/fullscreen.vert", "render/present.frag", "present", error);
    if (!program) {
        return std::nullopt;
    }
    GLuint vertex_array = 0;
    gl.glCreateVertexArrays(1, &vertex_array);
    Presenter presenter(gl, std::move(*program), host::GlVertexArray(gl, vertex_array));
    if (!host::check_gl_errors(gl, "creating the present program", error)) {
        return std::nullopt;
    }
    return presenter;
}

void Presenter::draw(const PresentSource& source, int height) const {
    const GLuint program = program_.id();
    gl_->glProgramUniform1i(program, gl_->glGetUniformLocation(program, "u_scale"), source.scale);
    gl_->glProgramUniform1i(program, gl_->glGetUniformLocation(program, "u_target_height"), height);
    gl_->glDisable(GL_BLEND);
    gl_->glUseProgram(program);
    gl_->glBindVertexArray(vertex_array_.id());
    gl_->glBindTextureUnit(0, source.texture);
    gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
    gl_->glBindTextureUnit(0, 0);
    gl_->glBindVertexArray(0);
    gl_->glUseProgram(0);
}

void Presenter::draw_to_window(const PresentSource& source, int width, int height) const {
    gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl_->glViewport(0, 0, width, height);
    draw(source, height);
}

std::optional<render::GreyImage> Presenter::capture(const PresentSource& source, int width,
                                                    int height, std::string& error) const {
    std::optional<host::FloatTarget> target =
        host::FloatTarget::create(*gl_, width, height, 1, error);
    if (!target) {
        return std::nullopt;
    }
    target->bind();
    draw(source, height);
    gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    std::optional<std::vector<float>> texels = target->read_back(error);
    if (!texels || !host::check_gl_errors(*gl_, "capturing the window", error)) {
        return std::nullopt;
    }
    // The target's rows are bottom-up, as the window's.
    render::GreyImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
        const float* row = texels->data() + static_cast<std::size_t>(height - 1 - y) *
                                                static_cast<std::size_t>(width);
        for (int x = 0; x < width; ++x) {
            const float grey = std::round(row[x] * 255.0f);
            image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)] =
                static_cast<std::uint8_t>(std::clamp(grey, 0.0f, 255.0f));
        }
    }
    return image;
}

} // namespace hf::viewer
