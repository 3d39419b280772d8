#include "host/field_probe.hpp"

#include <algorithm>
#include <stdexcept>

#include "hf2glsl/glsl_sources.hpp"

#include "host/gl/float_target.hpp"
#include "host/gl/float_texture.hpp"
#include "host/gl/gl_errors.hpp"
#include "host/gl/shader_program.hpp"

namespace hf::host {
namespace {

/// Points per draw: the point texture and the target are at most this wide and high.
constexpr int k_batch_width = 256;
constexpr int k_batch_height = 256;

} // namespace

FieldProbe::FieldProbe(const GlFunctions& gl, GlProgram program, GlVertexArray vertex_array)
    : gl_(&gl), program_(std::move(program)), vertex_array_(std::move(vertex_array)) {
    params_location_ = gl.glGetUniformLocation(program_.id(), "u_a[0]");
    if (params_location_ < 0) {
        params_location_ = gl.glGetUniformLocation(program_.id(), "u_a");
    }
    first_location_ = gl.glGetUniformLocation(program_.id(), "u_first");
}

std::optional<FieldProbe> FieldProbe::create(const GlFunctions& gl, std::string_view model_glsl,
                                             std::string& error) {
    return build(gl, model_glsl, "render/field_probe_main.glsl", error);
}

std::optional<FieldProbe> FieldProbe::create_interval(const GlFunctions& gl,
                                                      std::string_view model_glsl,
                                                      std::string& error) {
    return build(gl, model_glsl, "render/field_probe_interval_main.glsl", error);
}

std::optional<FieldProbe> FieldProbe::create_attributes(const GlFunctions& gl,
                                                        std::string_view model_glsl,
                                                        std::string& error) {
    return build(gl, model_glsl, "render/field_probe_attributes_main.glsl", error);
}

std::optional<FieldProbe> FieldProbe::build(const GlFunctions& gl, std::string_view model_glsl,
                                            const char* main_file, std::string& error) {
    std::string vertex;
    std::string probe_main;
    try {
        vertex = glsl_source("render/fullscreen.vert");
        probe_main = glsl_source(main_file);
    } catch (const std::runtime_error& e) {
        error = std::string("the field probe's shaders are missing: ") + e.what();
        return std::nullopt;
    }
    // "#line 1 0" numbers the model's lines as in its own text (source 0); the probe's main is
    // source 1, so the info log says which part an error is in.
    const ShaderStage stages[] = {
        {GL_VERTEX_SHADER, {vertex}},
        {GL_FRAGMENT_SHADER,
         {"#version 450\n#line 1 0\n", model_glsl, "\n#line 1 1\n", probe_main}},
    };
    std::optional<GlProgram> program = build_program(gl, stages, error);
    if (!program) {
        return std::nullopt;
    }
    GLuint vertex_array = 0;
    gl.glCreateVertexArrays(1, &vertex_array);
    return FieldProbe(gl, std::move(*program), GlVertexArray(gl, vertex_array));
}

void FieldProbe::set_params(std::span<const float> params) const {
    if (params_location_ >= 0 && !params.empty()) {
        // Elements past the end of u_a are ignored by GL (OpenGL 4.5, section 7.6.1).
        gl_->glProgramUniform1fv(program_.id(), params_location_,
                                 static_cast<GLsizei>(params.size()), params.data());
    }
}

std::optional<std::vector<float>> FieldProbe::evaluate(std::span<const glm::vec3> points,
                                                       std::span<const float> params,
                                                       std::string& error) const {
    set_params(params);
    std::vector<float> values(points.size());
    constexpr std::size_t k_batch = std::size_t{k_batch_width} * k_batch_height;
    for (std::size_t start = 0; start < points.size(); start += k_batch) {
        const std::size_t count = std::min(k_batch, points.size() - start);
        const std::span<const glm::vec3> inputs[] = {points.subspan(start, count)};
        if (!evaluate_batch(inputs, 1, values.data() + start, error)) {
            return std::nullopt;
        }
    }
    return values;
}

std::optional<std::vector<float>> FieldProbe::evaluate_attributes(std::span<const glm::vec3> points,
                                                                  std::span<const float> params,
                                                                  int s_length,
                                                                  std::string& error) const {
    if (first_location_ < 0) {
        error = "attribute probe: the program has no u_first (not made by create_attributes)";
        return std::nullopt;
    }
    set_params(params);
    const std::size_t length = static_cast<std::size_t>(std::max(s_length, 0));
    std::vector<float> attributes(points.size() * length);
    std::vector<float> four;
    constexpr std::size_t k_batch = std::size_t{k_batch_width} * k_batch_height;
    for (std::size_t first = 0; first < length; first += 4) {
        gl_->glProgramUniform1i(program_.id(), first_location_, static_cast<GLint>(first));
        for (std::size_t start = 0; start < points.size(); start += k_batch) {
            const std::size_t count = std::min(k_batch, points.size() - start);
            const std::span<const glm::vec3> inputs[] = {points.subspan(start, count)};
            four.resize(4 * count);
            if (!evaluate_batch(inputs, 4, four.data(), error)) {
                return std::nullopt;
            }
            for (std::size_t i = 0; i < count; ++i) {
                for (std::size_t k = first; k < std::min(first + 4, length); ++k) {
                    attributes[(start + i) * length + k] = four[4 * i + (k - first)];
                }
            }
        }
    }
    return attributes;
}

std::optional<std::vector<glm::vec2>> FieldProbe::evaluate_boxes(std::span<const glm::vec3> lo,
                                                                 std::span<const glm::vec3> hi,
                                                                 std::span<const float> params,
                                                                 std::string& error) const {
    if (lo.size() != hi.size()) {
        error = "interval probe: as many minimum as maximum corners are needed";
        return std::nullopt;
    }
    set_params(params);
    std::vector<float> values(2 * lo.size());
    constexpr std::size_t k_batch = std::size_t{k_batch_width} * k_batch_height;
    for (std::size_t start = 0; start < lo.size(); start += k_batch) {
        const std::size_t count = std::min(k_batch, lo.size() - start);
        const std::span<const glm::vec3> inputs[] = {lo.subspan(start, count),
                                                     hi.subspan(start, count)};
        if (!evaluate_batch(inputs, 2, values.data() + 2 * start, error)) {
            return std::nullopt;
        }
    }
    std::vector<glm::vec2> intervals(lo.size());
    for (std::size_t i = 0; i < lo.size(); ++i) {
        intervals[i] = {values[2 * i], values[2 * i + 1]};
    }
    return intervals;
}

bool FieldProbe::evaluate_batch(std::span<const std::span<const glm::vec3>> inputs, int channels,
                                float* values, std::string& error) const {
    const int count = static_cast<int>(inputs[0].size());
    const int width = std::min(count, k_batch_width);
    const int height = (count + width - 1) / width;
    std::vector<GlTexture> textures;
    for (const std::span<const glm::vec3> points : inputs) {
        std::vector<float> texels(static_cast<std::size_t>(width) * height * 3, 0.0f);
        for (std::size_t i = 0; i < points.size(); ++i) {
            texels[3 * i] = points[i].x;
            texels[3 * i + 1] = points[i].y;
            texels[3 * i + 2] = points[i].z;
        }
        std::optional<GlTexture> texture =
            create_float_texture(*gl_, width, height, 3, texels, error);
        if (!texture) {
            return false;
        }
        textures.push_back(std::move(*texture));
    }
    std::optional<FloatTarget> target = FloatTarget::create(*gl_, width, height, channels, error);
    if (!target) {
        return false;
    }
    target->bind();
    gl_->glUseProgram(program_.id());
    for (std::size_t unit = 0; unit < textures.size(); ++unit) {
        gl_->glBindTextureUnit(static_cast<GLuint>(unit), textures[unit].id());
    }
    gl_->glBindVertexArray(vertex_array_.id());
    gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
    gl_->glBindVertexArray(0);
    for (std::size_t unit = 0; unit < textures.size(); ++unit) {
        gl_->glBindTextureUnit(static_cast<GLuint>(unit), 0);
    }
    gl_->glUseProgram(0);
    gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    if (!check_gl_errors(*gl_, "field probe draw", error)) {
        return false;
    }
    std::optional<std::vector<float>> result = target->read_back(error);
    if (!result) {
        return false;
    }
    std::copy_n(result->begin(), static_cast<std::size_t>(count) * channels, values);
    return true;
}

} // namespace hf::host
