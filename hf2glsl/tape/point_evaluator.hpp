#pragma once
// A tape's value at a point, in double, with the reference's run-time rules: the CPU twin of the
// interpreter shader's point form (docs/tape.md).

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// Evaluates one tape at points. Keeps a register file: give each thread its own.
class PointEvaluator {
  public:
    /// `tape` must outlive the evaluator.
    explicit PointEvaluator(const Tape& tape);

    /// The field at `p`; NaN when the evaluation fails (`last_error()` then says why).
    double value(const glm::dvec3& p);

    /// Most points of one values() call.
    static constexpr std::size_t k_batch = 8;

    /// The field at each of `points` (at most k_batch) into `out`, as value() gives it point by
    /// point (NaN where it fails), in one pass over the tape; attributes() and last_error() are
    /// not set. Throws std::invalid_argument for more points than k_batch or a shorter `out`.
    void values(std::span<const glm::dvec3> points, std::span<double> out);

    /// s[1], s[2], ... after the last value() call (empty when the tape has none).
    std::span<const double> attributes() const { return attributes_; }

    /// Message of the last failed evaluation (static text), nullptr when it succeeded.
    const char* last_error() const { return last_error_; }

    /// Every register after the last value() call (tests, the pruning's checks).
    std::span<const double> registers() const {
        return std::span<const double>(registers_).first(code_.size());
    }

  private:
    const Tape& tape_;
    /// The tape's instructions, missing operands and guards pointing at constant registers.
    std::vector<Instruction> code_;
    /// One a register, then a 0 and a 1 (the missing operands and guards).
    std::vector<double> registers_;
    std::vector<double> attributes_;
    /// values()'s registers: k_batch lanes a register, made on its first call.
    std::vector<double> batch_;
    const char* last_error_ = nullptr;
};

/// The value of one operation on `a`, `b`, `c` (unused operands ignored) as the point
/// evaluator computes it (the same inline code); `error` receives its run-time error (static
/// text, the built-in's message), if any, else nullptr.
double apply(Op op, double constant, double a, double b, double c, const char*& error);

} // namespace hf::tape
