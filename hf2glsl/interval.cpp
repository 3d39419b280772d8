// Interval twins of the run-time rules (hf2glsl/runtime.cpp). Twin:
// glsl/library/interval_core.glsl.

#include "hf2glsl/interval.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hf2glsl/runtime.hpp"

namespace hf::iv {
namespace {

constexpr double k_pi = std::numbers::pi;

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
    Interval r = widen(detail::corners({f(a.lo), f(a.hi)}));
    if (holds_phase(a.lo, a.hi, top)) {
        r.hi = 1.0;
    }
    if (holds_phase(a.lo, a.hi, top + k_pi)) {
        r.lo = -1.0;
    }
    return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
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
    return widen(detail::corners({at_lo, at_hi}));
}

} // namespace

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
        return detail::exact(v);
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

Interval exp(Interval a) {
    return increasing(a, [](double v) { return std::exp(v); });
}

Interval sin(Interval a) {
    return periodic(a, 0.5 * k_pi, [](double v) { return std::sin(v); });
}

Interval cos(Interval a) {
    return periodic(a, 0.0, [](double v) { return std::cos(v); });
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
