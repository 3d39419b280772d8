#pragma once
// Interval bounds of a HyperFun field over an axis-aligned box (docs/interval.md). The CPU
// evaluator's Evaluator::interval() and the generated GLSL hf_model_interval() return one.
// The operations of namespace iv are the interval twins of hf2glsl/runtime.hpp; their GLSL
// twins are in glsl/library/interval_core.glsl.

#include <limits>
#include <span>

namespace hf {

/// A closed range [lo, hi] of values. Containment guarantee of every producer: each value of the
/// field at a point of the box where the evaluation does not fail lies in [lo, hi]. "Unknown" is
/// {-inf, +inf}; a box where every evaluation fails may give any interval with hi < 0.
struct Interval {
    double lo;
    double hi;
};

inline constexpr double k_inf = std::numeric_limits<double>::infinity();

/// The interval that says nothing: {-inf, +inf}.
inline constexpr Interval k_unknown_interval{-k_inf, k_inf};

/// One argument of an interval form of a built-in: an interval, or an array of intervals
/// (pointer and length; a mutating function writes through `data`).
struct IntervalArg {
    Interval real{0.0, 0.0};
    Interval* data = nullptr;
    int length = 0;
};

/// What an interval evaluation learnt besides its value. `all_failed`: every point of the box
/// fails (a run-time error the same for all of them, or a domain error for every value), so the
/// result is {-inf, -inf}. `gave_up`: nothing is known (a condition or an index that differs
/// within the box, a function without interval form), so the result is unknown.
struct IntervalStatus {
    bool all_failed = false;
    bool gave_up = false;
    /// Every point fails; `message` is ignored (the point evaluator's reason).
    void fail(const char* /*message*/) { all_failed = true; }
    void give_up() { gave_up = true; }
    /// The evaluation can stop: its result is decided.
    bool failed() const { return all_failed || gave_up; }
};

namespace iv {

/// Relative widening of each bound of an operation (in units of the largest operand or result
/// magnitude): covers rounding that is not monotone (libm, a formula that differs from the point
/// formula by rounding only) and floating-point contraction. 2^-48, about 16 ulps of a double.
inline constexpr double k_relative = 0x1p-48;

/// [v, v].
inline constexpr Interval point(double v) { return {v, v}; }
/// The smallest interval holding both.
Interval hull(Interval a, Interval b);
/// The bounds moved outward by k_relative * magnitude plus the smallest normal double (NaN bounds
/// become -inf / +inf).
Interval widen(Interval a, double magnitude);
/// Each bound of `a` widened by k_relative times its own magnitude.
Interval widen(Interval a);
/// True when both bounds are the same number.
inline bool is_point(Interval a) { return a.lo == a.hi; }

Interval neg(Interval a);
Interval add(Interval a, Interval b);
Interval sub(Interval a, Interval b);
Interval mul(Interval a, Interval b);
/// a * a: [0, max^2] when a holds 0.
Interval square(Interval a);
/// a / b over the points with |b| >= EPS (the others fail); fails for all when there are none.
Interval divide(Interval a, Interval b, IntervalStatus& status);
/// a ^ b (runtime.cpp's rules); gives up unless b is a single number.
Interval power(Interval a, Interval b, IntervalStatus& status);
Interval set_union(Interval f1, Interval f2);
Interval set_intersection(Interval f1, Interval f2);
Interval set_subtraction(Interval f1, Interval f2);
Interval max(Interval a, Interval b);
Interval min(Interval a, Interval b);
Interval abs(Interval a);
Interval sqrt(Interval a, IntervalStatus& status);
Interval exp(Interval a);
Interval sin(Interval a);
Interval cos(Interval a);
/// round_half_up of both bounds (it is monotone).
Interval round_half_up(Interval a);

/// Truth of a condition value (|v| >= EPS): 1 true for every point, 0 false for every point, -1
/// when it differs within the box.
int truth(Interval v);
/// A relational or logical result: [1, 1], [0, 0] or [0, 1].
Interval truth_value(int truth);
/// HyperFun's ~ (1 where a is false): [1, 1], [0, 0] or [0, 1].
Interval logical_not(Interval a);
/// HyperFun's && and || (1 or 0): a side that decides alone (false for and, true for or)
/// decides even when the other differs within the box.
Interval logical_and(Interval a, Interval b);
Interval logical_or(Interval a, Interval b);
Interval less(Interval a, Interval b);
Interval less_equal(Interval a, Interval b);
Interval equal(Interval a, Interval b);
Interval not_equal(Interval a, Interval b);

/// f of a single number: that value, as the point evaluator computes it (unknown for NaN).
template <class F> Interval at_point(Interval a, F f) {
    const double v = f(a.lo);
    return v == v ? point(v) : k_unknown_interval;
}
/// An increasing function applied to both bounds, then widened (libm is not promised to be
/// monotone); exact for a single number.
template <class F> Interval increasing(Interval a, F f) {
    return is_point(a) ? at_point(a, f) : widen({f(a.lo), f(a.hi)});
}
/// A decreasing function applied to both bounds, then widened; exact for a single number.
template <class F> Interval decreasing(Interval a, F f) {
    return is_point(a) ? at_point(a, f) : widen({f(a.hi), f(a.lo)});
}

} // namespace iv
} // namespace hf
