#pragma once
// Float boxes and sample points for the interval probe tests, and one run of both probes
// (host/field_probe.hpp) over them through EGL.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "host/field_probe.hpp"
#include "tests/gpu/backends.hpp"
#include "tests/interval/boxes.hpp"

namespace hf::test {

/// Boxes as floats, with the samples of box b at points[first_point[b] .. first_point[b + 1]).
struct ProbeBoxes {
    std::vector<glm::vec3> lo;
    std::vector<glm::vec3> hi;
    std::vector<glm::vec3> points;
    std::vector<std::size_t> first_point;

    /// Adds `box` and its samples (clamped into the float box).
    void add(const Box& box, const std::vector<glm::dvec3>& samples) {
        lo.emplace_back(box.lo);
        hi.emplace_back(box.hi);
        first_point.push_back(points.size());
        for (const glm::dvec3& p : samples) {
            points.push_back(glm::clamp(glm::vec3(p), lo.back(), hi.back()));
        }
    }
};

/// hf_model at every sample and hf_model_interval over every box of a model's GLSL (no
/// parameters).
struct ProbeValues {
    std::vector<float> values;
    std::vector<glm::vec2> intervals;
};

/// Runs both probes on `glsl` over `boxes`; nullopt and `error` when GL or a probe fails.
inline std::optional<ProbeValues> run_probes(const std::string& glsl, const ProbeBoxes& boxes,
                                             std::string& error) {
    const std::unique_ptr<host::GlContext> context = create_context(Backend::Egl, error);
    if (context == nullptr) {
        return std::nullopt;
    }
    std::optional<host::FieldProbe> point_probe =
        host::FieldProbe::create(context->gl(), glsl, error);
    std::optional<std::vector<float>> values =
        point_probe ? point_probe->evaluate(boxes.points, {}, error) : std::nullopt;
    std::optional<host::FieldProbe> interval_probe =
        values ? host::FieldProbe::create_interval(context->gl(), glsl, error) : std::nullopt;
    std::optional<std::vector<glm::vec2>> intervals =
        interval_probe ? interval_probe->evaluate_boxes(boxes.lo, boxes.hi, {}, error)
                       : std::nullopt;
    if (!intervals) {
        return std::nullopt;
    }
    return ProbeValues{std::move(*values), std::move(*intervals)};
}

} // namespace hf::test
