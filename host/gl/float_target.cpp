#include "host/gl/float_target.hpp"

#include <cstdio>

#include "host/gl/float_texture.hpp"

namespace hf::host {

FloatTarget::FloatTarget(const GlFunctions& gl, std::vector<GlTexture> textures,
                         GlFramebuffer framebuffer, int width, int height, int channels)
    : gl_(&gl), textures_(std::move(textures)), framebuffer_(std::move(framebuffer)), width_(width),
      height_(height), channels_(channels) {}

std::optional<FloatTarget> FloatTarget::create(const GlFunctions& gl, int width, int height,
                                               int channels, std::string& error, int attachments) {
    if (channels == 3) {
        error = "float target: GL_RGB32F is not colour-renderable; use 4 channels";
        return std::nullopt;
    }
    if (attachments < 1 || attachments > 4) {
        error = "float target: 1 to 4 attachments";
        return std::nullopt;
    }
    std::vector<GlTexture> textures;
    for (int k = 0; k < attachments; ++k) {
        std::optional<GlTexture> texture =
            create_float_texture(gl, width, height, channels, {}, error);
        if (!texture) {
            return std::nullopt;
        }
        textures.push_back(std::move(*texture));
    }
    GLuint id = 0;
    gl.glCreateFramebuffers(1, &id);
    GlFramebuffer framebuffer(gl, id);
    std::vector<GLenum> buffers;
    for (int k = 0; k < attachments; ++k) {
        const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k);
        gl.glNamedFramebufferTexture(id, attachment, textures[static_cast<std::size_t>(k)].id(), 0);
        buffers.push_back(attachment);
    }
    gl.glNamedFramebufferDrawBuffers(id, attachments, buffers.data());
    const GLenum status = gl.glCheckNamedFramebufferStatus(id, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char text[64];
        std::snprintf(text, sizeof text, "float target: framebuffer incomplete (status 0x%04X)",
                      status);
        error = text;
        return std::nullopt;
    }
    return FloatTarget(gl, std::move(textures), std::move(framebuffer), width, height, channels);
}

void FloatTarget::bind() const {
    gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_.id());
    gl_->glViewport(0, 0, width_, height_);
}

std::optional<std::vector<float>> FloatTarget::read_back(std::string& error, int attachment) const {
    return read_float_texture(*gl_, texture(attachment), width_, height_, channels_, error);
}

bool FloatTarget::read_channel(int attachment, int channel, std::span<float> out,
                               std::string& error) const {
    return read_float_channel(*gl_, texture(attachment), width_, height_, channel, out, error);
}

} // namespace hf::host
