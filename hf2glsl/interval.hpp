#pragma once
// Interval bounds of a HyperFun field over an axis-aligned box (docs/interval.md). The CPU
// evaluator's Evaluator::interval() and the generated GLSL hf_model_interval() return one.
// The operations of namespace iv are the interval twins of hf2glsl/runtime.hpp; their GLSL
// twins are in glsl/library/interval_core.glsl.

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>

#include "hf2glsl/runtime.hpp"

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

// The operations that the evaluators' loops call for almost every instruction (arithmetic, the
// R-functions, comparisons) are inline here; the rest are in interval.cpp.

/// [v, v].
inline constexpr Interval point(double v) { return {v, v}; }
/// True when both bounds are the same number.
inline bool is_point(Interval a) { return a.lo == a.hi; }

namespace detail {

/// The result of an operation on single numbers: that number (unknown for NaN).
inline Interval exact(double v) { return std::isnan(v) ? k_unknown_interval : point(v); }

/// `v` moved down by k_relative * m plus the smallest normal; a lower bound of +inf becomes the
/// largest double, NaN -inf.
inline double down(double v, double m) {
    if (std::isnan(v)) {
        return -k_inf;
    }
    if (v == k_inf) {
        return DBL_MAX;
    }
    const double step = std::isnan(m) ? k_inf : k_relative * m + DBL_MIN;
    return v - step;
}

/// `v` moved up by k_relative * m plus the smallest normal; an upper bound of -inf becomes the
/// lowest double, NaN +inf.
inline double up(double v, double m) {
    if (std::isnan(v)) {
        return k_inf;
    }
    if (v == -k_inf) {
        return -DBL_MAX;
    }
    const double step = std::isnan(m) ? k_inf : k_relative * m + DBL_MIN;
    return v + step;
}

/// True when both are the same double, bit for bit.
inline bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// Smallest and largest of the numbers that are not NaN; unknown when all are NaN or any is.
inline Interval corners(std::initializer_list<double> values) {
    double lo = k_inf;
    double hi = -k_inf;
    for (const double v : values) {
        if (std::isnan(v)) {
            return k_unknown_interval;
        }
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    return {lo, hi};
}

} // namespace detail

/// The smallest interval holding both.
inline Interval hull(Interval a, Interval b) {
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
/// The bounds moved outward by k_relative * magnitude plus the smallest normal double (NaN bounds
/// become -inf / +inf).
inline Interval widen(Interval a, double magnitude) {
    return {detail::down(a.lo, magnitude), detail::up(a.hi, magnitude)};
}
/// Each bound of `a` widened by k_relative times its own magnitude.
inline Interval widen(Interval a) {
    return {detail::down(a.lo, std::abs(a.lo)), detail::up(a.hi, std::abs(a.hi))};
}

inline Interval neg(Interval a) { return {-a.hi, -a.lo}; }

// Operations on two single numbers give the single number the point evaluator computes (the
// same IEEE operation), unwidened: constants and loop counters stay exact.

inline Interval add(Interval a, Interval b) {
    if (is_point(a) && is_point(b)) {
        return detail::exact(a.lo + b.lo);
    }
    return {detail::down(a.lo + b.lo, std::abs(a.lo) + std::abs(b.lo)),
            detail::up(a.hi + b.hi, std::abs(a.hi) + std::abs(b.hi))};
}
inline Interval sub(Interval a, Interval b) { return add(a, neg(b)); }
inline Interval mul(Interval a, Interval b) {
    if (is_point(a) && is_point(b)) {
        return detail::exact(a.lo * b.lo);
    }
    // A factor that is one number (the same bits: not -0 and +0) gives each product twice;
    // corners keeps the first of equal values, so two of them give the same bounds.
    if (detail::same_bits(a.lo, a.hi)) {
        return widen(detail::corners({a.lo * b.lo, a.lo * b.hi}));
    }
    if (detail::same_bits(b.lo, b.hi)) {
        return widen(detail::corners({a.lo * b.lo, a.hi * b.lo}));
    }
    return widen(detail::corners({a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi}));
}
/// a * a: [0, max^2] when a holds 0.
inline Interval square(Interval a) {
    if (is_point(a)) {
        return detail::exact(a.lo * a.lo);
    }
    const double l = a.lo * a.lo;
    const double h = a.hi * a.hi;
    // A square is never negative: widening does not take the lower bound below 0.
    Interval r{};
    if (a.lo >= 0.0) {
        r = widen({l, h});
    } else if (a.hi <= 0.0) {
        r = widen({h, l});
    } else {
        r = widen({0.0, std::max(l, h)});
    }
    return {std::max(r.lo, 0.0), r.hi};
}

namespace detail {

/// a / b for b of one sign (b.lo >= EPS or b.hi <= -EPS).
inline Interval divide_one_sign(Interval a, Interval b) {
    if (is_point(a) && is_point(b)) {
        return exact(a.lo / b.lo);
    }
    // A divisor that is one number: each quotient twice (as in mul).
    if (same_bits(b.lo, b.hi)) {
        return widen(corners({a.lo / b.lo, a.hi / b.lo}));
    }
    return widen(corners({a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi}));
}

} // namespace detail

/// a / b over the points with |b| >= EPS (the others fail); fails for all when there are none.
inline Interval divide(Interval a, Interval b, IntervalStatus& status) {
    const bool negative = b.lo <= -k_eps;
    const bool positive = b.hi >= k_eps;
    if (!negative && !positive) {
        status.fail("division by zero");
        return point(0.0);
    }
    if (negative && positive) {
        return hull(detail::divide_one_sign(a, {b.lo, -k_eps}),
                    detail::divide_one_sign(a, {k_eps, b.hi}));
    }
    return negative ? detail::divide_one_sign(a, {b.lo, std::min(b.hi, -k_eps)})
                    : detail::divide_one_sign(a, {std::max(b.lo, k_eps), b.hi});
}
/// a ^ b (runtime.cpp's rules); gives up unless b is a single number.
Interval power(Interval a, Interval b, IntervalStatus& status);
inline Interval set_union(Interval f1, Interval f2) {
    return widen({ops::set_union(f1.lo, f2.lo), ops::set_union(f1.hi, f2.hi)});
}
inline Interval set_intersection(Interval f1, Interval f2) {
    return widen({ops::set_intersection(f1.lo, f2.lo), ops::set_intersection(f1.hi, f2.hi)});
}
inline Interval set_subtraction(Interval f1, Interval f2) { return set_intersection(f1, neg(f2)); }
inline Interval max(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }
inline Interval min(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
inline Interval abs(Interval a) {
    if (a.lo >= 0.0) {
        return a;
    }
    if (a.hi <= 0.0) {
        return neg(a);
    }
    return {0.0, std::max(-a.lo, a.hi)};
}
/// sqrt over the points with a >= 0 (the others fail); fails for all when there are none.
inline Interval sqrt(Interval a, IntervalStatus& status);
Interval exp(Interval a);
Interval sin(Interval a);
Interval cos(Interval a);
/// round_half_up of both bounds (it is monotone).
inline Interval round_half_up(Interval a) {
    return {ops::round_half_up(a.lo), ops::round_half_up(a.hi)};
}

/// Truth of a condition value (|v| >= EPS): 1 true for every point, 0 false for every point, -1
/// when it differs within the box.
inline int truth(Interval v) {
    if (v.lo >= k_eps || v.hi <= -k_eps) {
        return 1;
    }
    if (v.lo > -k_eps && v.hi < k_eps) {
        return 0;
    }
    return -1;
}
/// A relational or logical result: [1, 1], [0, 0] or [0, 1].
inline Interval truth_value(int truth) {
    return truth < 0 ? Interval{0.0, 1.0} : point(truth > 0 ? 1.0 : 0.0);
}
/// HyperFun's ~ (1 where a is false): [1, 1], [0, 0] or [0, 1].
inline Interval logical_not(Interval a) {
    const int t = truth(a);
    return truth_value(t < 0 ? -1 : 1 - t);
}
/// HyperFun's && and || (1 or 0): a side that decides alone (false for and, true for or)
/// decides even when the other differs within the box.
Interval logical_and(Interval a, Interval b);
Interval logical_or(Interval a, Interval b);
inline Interval less(Interval a, Interval b) {
    return truth_value(a.hi < b.lo ? 1 : (a.lo >= b.hi ? 0 : -1));
}
inline Interval less_equal(Interval a, Interval b) {
    return truth_value(a.hi <= b.lo ? 1 : (a.lo > b.hi ? 0 : -1));
}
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

inline Interval sqrt(Interval a, IntervalStatus& status) {
    if (a.hi < 0.0) {
        status.fail("square root of a negative value");
        return point(0.0);
    }
    return increasing({std::max(a.lo, 0.0), a.hi}, [](double v) { return std::sqrt(v); });
}

} // namespace iv
} // namespace hf
