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
    gl_->glProgramUniform1i(program, gl_->glGetUniformLocation(program, "u_colour"),
                            source.colour ? 1 : 0);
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

std::optional<std::vector<float>> Presenter::draw_offscreen(const PresentSource& source, int width,
                                                            int height, int channels,
                                                            std::string& error) const {
    std::optional<host::FloatTarget> target =
        host::FloatTarget::create(*gl_, width, height, channels, error);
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
    return texels;
}

namespace {

/// A channel 0..1 of the window as a byte.
std::uint8_t window_byte(float v) {
    return static_cast<std::uint8_t>(std::clamp(std::round(v * 255.0f), 0.0f, 255.0f));
}

} // namespace

std::optional<render::GreyImage> Presenter::capture(const PresentSource& source, int width,
                                                    int height, std::string& error) const {
    const std::optional<std::vector<float>> texels =
        draw_offscreen(source, width, height, 1, error);
    if (!texels) {
        return std::nullopt;
    }
    render::GreyImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(image.pixel_count());
    for (int y = 0; y < height; ++y) {
        const float* row = texels->data() + static_cast<std::size_t>(height - 1 - y) *
                                                static_cast<std::size_t>(width);
        for (int x = 0; x < width; ++x) {
            image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)] = window_byte(row[x]);
        }
    }
    return image;
}

std::optional<render::ColourImage> Presenter::capture_colour(const PresentSource& source, int width,
                                                             int height, std::string& error) const {
    const std::optional<std::vector<float>> texels =
        draw_offscreen(source, width, height, 4, error);
    if (!texels) {
        return std::nullopt;
    }
    render::ColourImage image;
    image.width = width;
    image.height = height;
    image.rgb.resize(3 * image.pixel_count());
    for (int y = 0; y < height; ++y) {
        const float* row = texels->data() + 4 * static_cast<std::size_t>(height - 1 - y) *
                                                static_cast<std::size_t>(width);
        for (int x = 0; x < width; ++x) {
            const std::size_t at =
                3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(x));
            for (std::size_t c = 0; c < 3; ++c) {
                image.rgb[at + c] = window_byte(row[4 * static_cast<std::size_t>(x) + c]);
            }
        }
    }
    return image;
}

} // namespace hf::viewer
