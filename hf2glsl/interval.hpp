#pragma once
// Interval bounds of a HyperFun field over an axis-aligned box (docs/interval.md). The CPU
// evaluator's Evaluator::interval() and the generated GLSL hf_model_interval() return one.

#include <limits>

namespace hf {

/// A closed range [lo, hi] of values. Containment guarantee of every producer: each value of the
/// field at a point of the box where the evaluation does not fail lies in [lo, hi]. "Unknown" is
/// {-inf, +inf}; a box where every evaluation fails may give any interval with hi < 0.
struct Interval {
    double lo;
    double hi;
};

/// The interval that says nothing: {-inf, +inf}.
inline constexpr Interval k_unknown_interval{-std::numeric_limits<double>::infinity(),
                                            std::numeric_limits<double>::infinity()};

} // namespace hf
