#include "host/gl/float_target.hpp"

#include <cstdio>

#include "host/gl/float_texture.hpp"

namespace hf::host {

FloatTarget::FloatTarget(const GlFunctions& gl, GlTexture texture, GlFramebuffer framebuffer,
                         int width, int height, int channels)
    : gl_(&gl), texture_(std::move(texture)), framebuffer_(std::move(framebuffer)), width_(width),
      height_(height), channels_(channels) {}

std::optional<FloatTarget> FloatTarget::create(const GlFunctions& gl, int width, int height,
                                               int channels, std::string& error) {
    if (channels == 3) {
        error = "float target: GL_RGB32F is not colour-renderable; use 4 channels";
        return std::nullopt;
    }
    std::optional<GlTexture> texture = create_float_texture(gl, width, height, channels, {}, error);
    if (!texture) {
        return std::nullopt;
    }
    GLuint id = 0;
    gl.glCreateFramebuffers(1, &id);
    GlFramebuffer framebuffer(gl, id);
    gl.glNamedFramebufferTexture(id, GL_COLOR_ATTACHMENT0, texture->id(), 0);
    gl.glNamedFramebufferDrawBuffer(id, GL_COLOR_ATTACHMENT0);
    const GLenum status = gl.glCheckNamedFramebufferStatus(id, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char text[64];
        std::snprintf(text, sizeof text, "float target: framebuffer incomplete (status 0x%04X)",
                      status);
        error = text;
        return std::nullopt;
    }
    return FloatTarget(gl, std::move(*texture), std::move(framebuffer), width, height, channels);
}

void FloatTarget::bind() const {
    gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_.id());
    gl_->glViewport(0, 0, width_, height_);
}

std::optional<std::vector<float>> FloatTarget::read_back(std::string& error) const {
    return read_float_texture(*gl_, texture_.id(), width_, height_, channels_, error);
}

} // namespace hf::host
