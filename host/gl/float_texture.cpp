#include "host/gl/float_texture.hpp"

#include <vector>

#include "host/gl/gl_errors.hpp"

namespace hf::host {
namespace {

constexpr GLenum k_internal_formats[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
constexpr GLenum k_formats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};

std::size_t float_count(int width, int height, int channels) {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
           static_cast<std::size_t>(channels);
}

} // namespace

std::optional<GlTexture> create_float_texture(const GlFunctions& gl, int width, int height,
                                              int channels, std::span<const float> texels,
                                              std::string& error) {
    if (channels < 1 || channels > 4) {
        error = "float texture: " + std::to_string(channels) + " channels (1 to 4 allowed)";
        return std::nullopt;
    }
    GLint max_size = 0;
    gl.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
        error = "float texture: size " + std::to_string(width) + " x " + std::to_string(height) +
                " is outside 1 to " + std::to_string(max_size);
        return std::nullopt;
    }
    if (!texels.empty() && texels.size() != float_count(width, height, channels)) {
        error = "float texture: " + std::to_string(texels.size()) + " floats given, " +
                std::to_string(float_count(width, height, channels)) + " needed";
        return std::nullopt;
    }
    GLuint id = 0;
    gl.glCreateTextures(GL_TEXTURE_2D, 1, &id);
    GlTexture texture(gl, id);
    gl.glTextureStorage2D(id, 1, k_internal_formats[channels - 1], width, height);
    gl.glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    if (!texels.empty()) {
        // Rows of floats are always 4-byte aligned, the default GL_UNPACK_ALIGNMENT.
        gl.glTextureSubImage2D(id, 0, 0, 0, width, height, k_formats[channels - 1], GL_FLOAT,
                               texels.data());
    }
    if (!check_gl_errors(gl, "float texture", error)) {
        return std::nullopt;
    }
    return texture;
}

std::optional<std::vector<float>> read_float_texture(const GlFunctions& gl, GLuint texture,
                                                     int width, int height, int channels,
                                                     std::string& error) {
    if (channels < 1 || channels > 4 || width < 1 || height < 1) {
        error = "float texture read-back: bad size or channel count";
        return std::nullopt;
    }
    std::vector<float> texels(float_count(width, height, channels));
    gl.glGetTextureImage(texture, 0, k_formats[channels - 1], GL_FLOAT,
                         static_cast<GLsizei>(texels.size() * sizeof(float)), texels.data());
    if (!check_gl_errors(gl, "float texture read-back", error)) {
        return std::nullopt;
    }
    return texels;
}

bool read_float_channel(const GlFunctions& gl, GLuint texture, int width, int height, int channel,
                        std::span<float> out, std::string& error) {
    constexpr GLenum k_channel_formats[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
    if (channel < 0 || channel > 3 || width < 1 || height < 1 ||
        out.size() != float_count(width, height, 1)) {
        error = "float texture channel read-back: bad size or channel";
        return false;
    }
    gl.glGetTextureImage(texture, 0, k_channel_formats[channel], GL_FLOAT,
                         static_cast<GLsizei>(out.size() * sizeof(float)), out.data());
    return check_gl_errors(gl, "float texture channel read-back", error);
}

} // namespace hf::host
