#pragma once
// A tape's value and gradient at a point in one pass (forward mode: each register carries its
// derivatives along x, y and z), for normals and distance estimates on the CPU (docs/tape.md).

#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// The field's value and gradient at a point.
struct ValueGradient {
    /// The point evaluator's value, bit for bit (NaN where the evaluation fails).
    double value = 0.0;
    /// d value / d (x, y, z); NaN where the evaluation fails. An op without a derivative
    /// (floor, int, sign, comparisons, not, and, or) contributes 0; at a kink (abs at 0, min and
    /// max where both are equal, Select) the derivative of the branch the value takes. A value
    /// that an unrolled loop finds by bisection (the SARDEF corner blend) gets the derivative of
    /// its bracket, not of the root: wrong there. Newton iterations (hfDEllipsoid) converge
    /// to the root's derivative with the root.
    glm::dvec3 gradient{0.0};
};

/// Evaluates one tape with derivatives. Keeps a register file: give each thread its own.
class GradientEvaluator {
  public:
    /// `tape` must outlive the evaluator.
    explicit GradientEvaluator(const Tape& tape);

    ValueGradient evaluate(const glm::dvec3& p);

  private:
    const Tape& tape_;
    std::vector<double> values_;
    std::vector<glm::dvec3> derivatives_;
};

} // namespace hf::tape
