#pragma once
// 2D textures of 32-bit floats, sampled with texelFetch.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/gl/gl_object.hpp"

namespace hf::host {

/// Creates a width x height texture with `channels` floats per texel (1 to 4: GL_R32F,
/// GL_RG32F, GL_RGB32F, GL_RGBA32F), one mip level, nearest filtering, clamped to the edge.
/// `texels` is empty (contents undefined) or holds width * height * channels floats, rows
/// bottom-up. Returns nullopt and sets `error` when the arguments are out of range or GL
/// reports an error.
std::optional<GlTexture> create_float_texture(const GlFunctions& gl, int width, int height,
                                              int channels, std::span<const float> texels,
                                              std::string& error);

/// Every texel of level 0 of a texture made by create_float_texture: width * height * channels
/// floats, rows bottom-up.
std::optional<std::vector<float>> read_float_texture(const GlFunctions& gl, GLuint texture,
                                                     int width, int height, int channels,
                                                     std::string& error);

/// Channel `channel` (0 to 3) of every texel of level 0 of a width x height texture made by
/// create_float_texture into `out` (width * height floats, rows bottom-up). Returns false and
/// sets `error` when the sizes or the channel are out of range or GL reports an error.
bool read_float_channel(const GlFunctions& gl, GLuint texture, int width, int height, int channel,
                        std::span<float> out, std::string& error);

} // namespace hf::host
