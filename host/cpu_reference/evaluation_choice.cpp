#include "host/cpu_reference/evaluation_choice.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"

namespace hf::render {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int k_points = 64;
constexpr int k_rounds = 3;

/// Points of the box from a fixed integer sequence (the same every run).
std::vector<glm::dvec3> sample_points(const Bbox& box) {
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    std::vector<glm::dvec3> points(k_points);
    for (glm::dvec3& p : points) {
        for (int axis = 0; axis < 3; ++axis) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
            p[axis] = box.min[static_cast<std::size_t>(axis)] +
                      u * (box.max[static_cast<std::size_t>(axis)] -
                           box.min[static_cast<std::size_t>(axis)]);
        }
    }
    return points;
}

/// Seconds `f` takes for the points.
double seconds_for(hf::Evaluator& f, const std::vector<glm::dvec3>& points) {
    const Clock::time_point start = Clock::now();
    for (const glm::dvec3& p : points) {
        f.value(p);
    }
    return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

Evaluation choose_cpu_evaluation(const CompileResult& model, const RenderOptions& options) {
    tape::LowerResult lowered = tape::lower(*model.program, options.params);
    if (!lowered.tape) {
        return Evaluation::Tree;
    }
    hf::Evaluator tree(model.program, options.params);
    hf::Evaluator taped(model.program, options.params);
    taped.use_tape(std::make_shared<const tape::Tape>(std::move(*lowered.tape)));
    const std::vector<glm::dvec3> points = sample_points(options.bbox);
    double best_tree = std::numeric_limits<double>::infinity();
    double best_tape = std::numeric_limits<double>::infinity();
    for (int round = 0; round < k_rounds; ++round) {
        best_tree = std::min(best_tree, seconds_for(tree, points));
        best_tape = std::min(best_tape, seconds_for(taped, points));
    }
    return best_tape <= best_tree ? Evaluation::Tape : Evaluation::Tree;
}

} // namespace hf::render
