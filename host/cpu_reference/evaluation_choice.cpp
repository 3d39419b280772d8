#include "host/cpu_reference/evaluation_choice.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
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

/// Seconds `f` takes for the points; infinity once they pass `limit`.
double seconds_for(hf::Evaluator& f, const std::vector<glm::dvec3>& points, double limit) {
    const Clock::time_point start = Clock::now();
    for (const glm::dvec3& p : points) {
        f.value(p);
        if (std::chrono::duration<double>(Clock::now() - start).count() > limit) {
            return std::numeric_limits<double>::infinity();
        }
    }
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Whether the tape's point evaluator is not slower than the tree's on the sample points.
bool tape_is_faster(const CompileResult& model, const RenderOptions& options,
                    const std::shared_ptr<const tape::Tape>& tape) {
    hf::Evaluator tree(model.program, options.params);
    hf::Evaluator taped(model.program, options.params);
    taped.use_tape(tape);
    const std::vector<glm::dvec3> points = sample_points(options.bbox);
    double best_tree = std::numeric_limits<double>::infinity();
    double best_tape = std::numeric_limits<double>::infinity();
    for (int round = 0; round < k_rounds; ++round) {
        best_tape = std::min(best_tape, seconds_for(taped, points, best_tape));
        // A round of the tree slower than the best of the tape cannot make it the choice:
        // cut short (the text model's tree takes 26 ms a round).
        best_tree = std::min(best_tree, seconds_for(tree, points, best_tape));
    }
    return best_tape <= best_tree;
}

} // namespace

CpuField prepare_cpu_field(const CompileResult& model, const RenderOptions& options) {
    if (options.evaluation == Evaluation::Glsl) {
        throw std::invalid_argument("the cpu back end evaluates the tape or the tree, not GLSL");
    }
    CpuField field;
    if (options.evaluation == Evaluation::Tree) {
        return field;
    }
    tape::LowerResult lowered = tape::lower(*model.program, options.params);
    if (!lowered.tape) {
        if (options.evaluation == Evaluation::Tape) {
            throw std::runtime_error("the model cannot be evaluated as a tape: " + lowered.reason);
        }
        return field;
    }
    auto tape = std::make_shared<const tape::Tape>(std::move(*lowered.tape));
    if (options.evaluation == Evaluation::Automatic && !tape_is_faster(model, options, tape)) {
        return field;
    }
    field.evaluation = Evaluation::Tape;
    field.tape = std::move(tape);
    return field;
}

Evaluation choose_cpu_evaluation(const CompileResult& model, const RenderOptions& options) {
    RenderOptions automatic = options;
    automatic.evaluation = Evaluation::Automatic;
    return prepare_cpu_field(model, automatic).evaluation;
}

} // namespace hf::render
