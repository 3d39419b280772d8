// Interval twins of the run-time rules (hf2glsl/runtime.cpp). Twin:
// glsl/library/interval_core.glsl.

#include "hf2glsl/interval.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>

#include "hf2glsl/runtime.hpp"

namespace hf::iv {
namespace {

constexpr double k_pi = std::numbers::pi;

/// The result of an operation on single numbers: that number (unknown for NaN).
Interval exact(double v) { return std::isnan(v) ? k_unknown_interval : point(v); }

/// `v` moved down by k_relative * m plus the smallest normal; a lower bound of +inf becomes the
/// largest double, NaN -inf.
double down(double v, double m) {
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
double up(double v, double m) {
    if (std::isnan(v)) {
        return k_inf;
    }
    if (v == -k_inf) {
        return -DBL_MAX;
    }
    const double step = std::isnan(m) ? k_inf : k_relative * m + DBL_MIN;
    return v + step;
}

/// Smallest and largest of the numbers that are not NaN; unknown when all are NaN or any is.
Interval corners(std::initializer_list<double> values) {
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

/// Whether some x0 + 2 k pi (k whole) lies in [lo, hi], counting points within a small margin
/// as inside (a generous answer only loosens the bound).
bool holds_phase(double lo, double hi, double x0) {
    const double margin = 0x1p-40 * (std::abs(lo) + std::abs(hi) + 1.0);
    const double k = std::ceil((lo - margin - x0) / (2.0 * k_pi));
    return x0 + 2.0 * k * k_pi <= hi + margin;
}

/// sin or cos (phase of the maximum `top`, of the minimum `top + pi`) over [lo, hi].
template <class F> Interval periodic(Interval a, double top, F f) {
    if (is_point(a)) {
        return at_point(a, f);
    }
    if (!(a.hi - a.lo < 2.0 * k_pi)) {
        return {-1.0, 1.0};
    }
    Interval r = widen(corners({f(a.lo), f(a.hi)}));
    if (holds_phase(a.lo, a.hi, top)) {
        r.hi = 1.0;
    }
    if (holds_phase(a.lo, a.hi, top + k_pi)) {
        r.lo = -1.0;
    }
    return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

/// a / b for b of one sign (b.lo >= EPS or b.hi <= -EPS).
Interval divide_one_sign(Interval a, Interval b) {
    if (is_point(a) && is_point(b)) {
        return exact(a.lo / b.lo);
    }
    return widen(corners({a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi}));
}

/// ops::power(a, b) over [lo, hi], where it is monotone (no zero inside, b a single number);
/// unknown when an end fails (a negative power underflowing there).
Interval power_one_sign(double lo, double hi, double b) {
    EvalStatus status;
    const double at_lo = ops::power(lo, b, status);
    const double at_hi = ops::power(hi, b, status);
    if (status.failed()) {
        return k_unknown_interval;
    }
    return widen(corners({at_lo, at_hi}));
}

} // namespace

Interval hull(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval widen(Interval a, double m) { return {down(a.lo, m), up(a.hi, m)}; }

Interval widen(Interval a) { return {down(a.lo, std::abs(a.lo)), up(a.hi, std::abs(a.hi))}; }

Interval neg(Interval a) { return {-a.hi, -a.lo}; }

// Operations on two single numbers give the single number the point evaluator computes (the
// same IEEE operation), unwidened: constants and loop counters stay exact.

Interval add(Interval a, Interval b) {
    if (is_point(a) && is_point(b)) {
        return exact(a.lo + b.lo);
    }
    return {down(a.lo + b.lo, std::abs(a.lo) + std::abs(b.lo)),
            up(a.hi + b.hi, std::abs(a.hi) + std::abs(b.hi))};
}

Interval sub(Interval a, Interval b) { return add(a, neg(b)); }

Interval mul(Interval a, Interval b) {
    if (is_point(a) && is_point(b)) {
        return exact(a.lo * b.lo);
    }
    return widen(corners({a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi}));
}

Interval square(Interval a) {
    if (is_point(a)) {
        return exact(a.lo * a.lo);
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

Interval divide(Interval a, Interval b, IntervalStatus& status) {
    const bool negative = b.lo <= -k_eps;
    const bool positive = b.hi >= k_eps;
    if (!negative && !positive) {
        status.fail("division by zero");
        return point(0.0);
    }
    if (negative && positive) {
        return hull(divide_one_sign(a, {b.lo, -k_eps}), divide_one_sign(a, {k_eps, b.hi}));
    }
    return negative ? divide_one_sign(a, {b.lo, std::min(b.hi, -k_eps)})
                    : divide_one_sign(a, {std::max(b.lo, k_eps), b.hi});
}

Interval power(Interval a, Interval b, IntervalStatus& status) {
    if (!is_point(b)) {
        status.give_up();
        return k_unknown_interval;
    }
    const double e = b.lo;
    if (is_point(a)) {
        EvalStatus point_status;
        const double v = ops::power(a.lo, e, point_status);
        if (point_status.failed()) {
            status.fail(point_status.error);
        }
        return exact(v);
    }
    const bool whole = e - std::floor(e) < k_eps;
    bool any = false;
    Interval r{k_inf, -k_inf};
    // |a| < EPS: 0 for a positive exponent, a failure otherwise.
    if (a.lo < k_eps && a.hi > -k_eps && e > k_eps) {
        r = point(0.0);
        any = true;
    }
    if (a.hi >= k_eps) {
        r = hull(r, power_one_sign(std::max(a.lo, k_eps), a.hi, e));
        any = true;
    }
    // A negative base has a value only for a whole exponent.
    if (a.lo <= -k_eps && whole) {
        r = hull(r, power_one_sign(a.lo, std::min(a.hi, -k_eps), e));
        any = true;
    }
    if (!any) {
        status.fail("power without a value");
        return point(0.0);
    }
    return r;
}

Interval set_union(Interval f1, Interval f2) {
    return widen({ops::set_union(f1.lo, f2.lo), ops::set_union(f1.hi, f2.hi)});
}

Interval set_intersection(Interval f1, Interval f2) {
    return widen({ops::set_intersection(f1.lo, f2.lo), ops::set_intersection(f1.hi, f2.hi)});
}

Interval set_subtraction(Interval f1, Interval f2) { return set_intersection(f1, neg(f2)); }

Interval max(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval min(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }

Interval abs(Interval a) {
    if (a.lo >= 0.0) {
        return a;
    }
    if (a.hi <= 0.0) {
        return neg(a);
    }
    return {0.0, std::max(-a.lo, a.hi)};
}

Interval sqrt(Interval a, IntervalStatus& status) {
    if (a.hi < 0.0) {
        status.fail("square root of a negative value");
        return point(0.0);
    }
    return increasing({std::max(a.lo, 0.0), a.hi}, [](double v) { return std::sqrt(v); });
}

Interval exp(Interval a) {
    return increasing(a, [](double v) { return std::exp(v); });
}

Interval sin(Interval a) {
    return periodic(a, 0.5 * k_pi, [](double v) { return std::sin(v); });
}

Interval cos(Interval a) {
    return periodic(a, 0.0, [](double v) { return std::cos(v); });
}

Interval round_half_up(Interval a) { return {ops::round_half_up(a.lo), ops::round_half_up(a.hi)}; }

int truth(Interval v) {
    if (v.lo >= k_eps || v.hi <= -k_eps) {
        return 1;
    }
    if (v.lo > -k_eps && v.hi < k_eps) {
        return 0;
    }
    return -1;
}

Interval truth_value(int truth) {
    return truth < 0 ? Interval{0.0, 1.0} : point(truth > 0 ? 1.0 : 0.0);
}

Interval logical_not(Interval a) {
    const int t = truth(a);
    return truth_value(t < 0 ? -1 : 1 - t);
}

namespace {

/// And (deciding 0) or or (deciding 1).
Interval logical(Interval a, Interval b, int deciding) {
    const int l = truth(a);
    const int r = truth(b);
    if (l == deciding || r == deciding) {
        return truth_value(deciding);
    }
    return truth_value(l < 0 || r < 0 ? -1 : 1 - deciding);
}

} // namespace

Interval logical_and(Interval a, Interval b) { return logical(a, b, 0); }

Interval logical_or(Interval a, Interval b) { return logical(a, b, 1); }

Interval less(Interval a, Interval b) {
    return truth_value(a.hi < b.lo ? 1 : (a.lo >= b.hi ? 0 : -1));
}

Interval less_equal(Interval a, Interval b) {
    return truth_value(a.hi <= b.lo ? 1 : (a.lo > b.hi ? 0 : -1));
}

Interval equal(Interval a, Interval b) {
    const Interval d = sub(a, b);
    if (d.lo > -k_eps && d.hi < k_eps) {
        return point(1.0);
    }
    return truth_value(d.lo >= k_eps || d.hi <= -k_eps ? 0 : -1);
}

Interval not_equal(Interval a, Interval b) {
    const Interval e = equal(a, b);
    return {1.0 - e.hi, 1.0 - e.lo};
}

} // namespace hf::iv
