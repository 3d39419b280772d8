#pragma once
// A framebuffer that renders into one float texture, and its read-back.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/gl/gl_object.hpp"

namespace hf::host {

/// `attachments` (1 to 4) width x height float textures of one format (1, 2 or 4 channels:
/// GL_R32F, GL_RG32F, GL_RGBA32F) attached as colour attachments 0, 1, ... of their own
/// framebuffer, fragment outputs 0, 1, ... drawing into them.
class FloatTarget {
  public:
    /// Makes the textures and the framebuffer. Returns nullopt and sets `error` when the size is
    /// out of range, the format is not colour-renderable (3 channels), `attachments` is not 1
    /// to 4 or the framebuffer is incomplete.
    static std::optional<FloatTarget> create(const GlFunctions& gl, int width, int height,
                                             int channels, std::string& error, int attachments = 1);

    /// Binds the framebuffer for drawing and sets the viewport to the whole texture.
    void bind() const;

    /// Every texel of attachment `attachment`: width * height * channels floats, rows bottom-up
    /// (row y = 0 first).
    std::optional<std::vector<float>> read_back(std::string& error, int attachment = 0) const;

    /// Channel `channel` of every texel of attachment `attachment` into `out` (width * height
    /// floats, rows as read_back): read_float_channel.
    bool read_channel(int attachment, int channel, std::span<float> out, std::string& error) const;

    /// A colour texture (sample it in a later pass) and the framebuffer it is attached to.
    GLuint texture(int attachment = 0) const {
        return textures_[static_cast<std::size_t>(attachment)].id();
    }
    GLuint framebuffer() const { return framebuffer_.id(); }
    /// Size in texels and floats per texel.
    int width() const { return width_; }
    int height() const { return height_; }
    int channels() const { return channels_; }

  private:
    FloatTarget(const GlFunctions& gl, std::vector<GlTexture> textures, GlFramebuffer framebuffer,
                int width, int height, int channels);

    const GlFunctions* gl_;
    std::vector<GlTexture> textures_;
    GlFramebuffer framebuffer_;
    int width_;
    int height_;
    int channels_;
};

} // namespace hf::host
