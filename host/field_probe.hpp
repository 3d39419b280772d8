#pragma once
// Evaluating a model's GLSL on the GPU at given points: one fragment per point reads its point
// from a float texture and writes hf_model(p) into an R32F target, which is read back. The
// interval probe does the same with boxes (two textures, their corners) and
// hf_model_interval into an RG32F target; the attribute probe writes four elements of the
// model's s (hf_model_attributes) into an RGBA32F target, one draw per four.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "host/gl/gl_object.hpp"

namespace hf::host {

/// A compiled probe program for one model. Belongs to the context whose functions made it,
/// which must be current whenever it is used or destroyed.
class FieldProbe {
  public:
    /// Compiles the probe for `model_glsl`, GLSL 4.50 text without a #version line that
    /// defines `float hf_model(vec3 p)` and optionally `uniform float u_a[N]`. Returns nullopt
    /// and sets `error` (with the driver's info log) when it does not compile or link.
    static std::optional<FieldProbe> create(const GlFunctions& gl, std::string_view model_glsl,
                                            std::string& error);

    /// As create(), for evaluate_boxes(): the model must define
    /// `vec2 hf_model_interval(vec3 box_min, vec3 box_max)` (docs/interval.md).
    static std::optional<FieldProbe>
    create_interval(const GlFunctions& gl, std::string_view model_glsl, std::string& error);

    /// As create(), for evaluate_attributes(): the model must have s, whose GLSL defines
    /// HF_S_LENGTH and `float hf_model_attributes(vec3 p, out float s[HF_S_LENGTH])`.
    static std::optional<FieldProbe>
    create_attributes(const GlFunctions& gl, std::string_view model_glsl, std::string& error);

    /// hf_model at each point, in order; NaN where the shader returns NaN. `params` are the
    /// values of u_a[0], u_a[1], ... (ignored when the shader does not use u_a). Returns
    /// nullopt and sets `error` when GL reports an error.
    std::optional<std::vector<float>> evaluate(std::span<const glm::vec3> points,
                                               std::span<const float> params,
                                               std::string& error) const;

    /// hf_model_interval over each box [lo[i], hi[i]] (as long as `lo`), in order: (lo, hi) per
    /// box. Only for a probe made by create_interval(); errors as evaluate().
    std::optional<std::vector<glm::vec2>> evaluate_boxes(std::span<const glm::vec3> lo,
                                                         std::span<const glm::vec3> hi,
                                                         std::span<const float> params,
                                                         std::string& error) const;

    /// The model's s after hf_model_attributes at each point: `s_length` floats per point, in
    /// order. Only for a probe made by create_attributes(); errors as evaluate().
    std::optional<std::vector<float>> evaluate_attributes(std::span<const glm::vec3> points,
                                                          std::span<const float> params,
                                                          int s_length, std::string& error) const;

  private:
    FieldProbe(const GlFunctions& gl, GlProgram program, GlVertexArray vertex_array);

    static std::optional<FieldProbe> build(const GlFunctions& gl, std::string_view model_glsl,
                                           const char* main_file, std::string& error);

    /// Sets u_a from `params`.
    void set_params(std::span<const float> params) const;

    /// Evaluates one batch of at most k_batch_width * k_batch_height inputs (one point list per
    /// input texture, all as long) into `values`, `channels` floats per input.
    bool evaluate_batch(std::span<const std::span<const glm::vec3>> inputs, int channels,
                        float* values, std::string& error) const;

    const GlFunctions* gl_;
    GlProgram program_;
    GlVertexArray vertex_array_;
    /// Location of u_a[0]; -1 when the model has no u_a or the compiler removed it.
    GLint params_location_ = -1;
    /// Location of the attribute probe's u_first; -1 in the other probes.
    GLint first_location_ = -1;
};

} // namespace hf::host
