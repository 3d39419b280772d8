#pragma once
// A framebuffer that renders into one float texture, and its read-back.

#include <optional>
#include <string>
#include <vector>

#include "host/gl/gl_object.hpp"

namespace hf::host {

/// A width x height float texture (1, 2 or 4 channels: GL_R32F, GL_RG32F, GL_RGBA32F) attached
/// as colour attachment 0 of its own framebuffer.
class FloatTarget {
  public:
    /// Makes the texture and the framebuffer. Returns nullopt and sets `error` when the size is
    /// out of range, the format is not colour-renderable (3 channels) or the framebuffer is
    /// incomplete.
    static std::optional<FloatTarget> create(const GlFunctions& gl, int width, int height,
                                             int channels, std::string& error);

    /// Binds the framebuffer for drawing and sets the viewport to the whole texture.
    void bind() const;

    /// Every texel: width * height * channels floats, rows bottom-up (row y = 0 first).
    std::optional<std::vector<float>> read_back(std::string& error) const;

    /// The colour texture (sample it in a later pass) and the framebuffer it is attached to.
    GLuint texture() const { return texture_.id(); }
    GLuint framebuffer() const { return framebuffer_.id(); }
    /// Size in texels and floats per texel.
    int width() const { return width_; }
    int height() const { return height_; }
    int channels() const { return channels_; }

  private:
    FloatTarget(const GlFunctions& gl, GlTexture texture, GlFramebuffer framebuffer, int width,
                int height, int channels);

    const GlFunctions* gl_;
    GlTexture texture_;
    GlFramebuffer framebuffer_;
    int width_;
    int height_;
    int channels_;
};

} // namespace hf::host
