// LIBRARY.md section 1: the built-in functions of the interpreter (int_calc.c). The operators
// (| & \ @ ~ ^ /) are in hf2glsl/runtime.cpp. Twin: glsl/library/math.glsl.

#include <cmath>

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"

namespace hf {
namespace {

using library::Args;
using library::k_real;

double eval_sqrt(Args args, EvalStatus& status) {
    const double v = args[0].real;
    if (v < 0.0) {
        status.fail("square root of a negative value");
        return 0.0;
    }
    return std::sqrt(v);
}

double eval_exp(Args args, EvalStatus&) { return std::exp(args[0].real); }

double eval_log(Args args, EvalStatus& status) {
    const double v = args[0].real;
    if (!(v > 0.0)) {
        status.fail("logarithm of a value <= 0");
        return 0.0;
    }
    return std::log(v);
}

double eval_logd(Args args, EvalStatus& status) {
    const double v = args[0].real;
    if (!(v > 0.0)) {
        status.fail("logarithm of a value <= 0");
        return 0.0;
    }
    return std::log10(v);
}

double eval_sin(Args args, EvalStatus&) { return std::sin(args[0].real); }

double eval_cos(Args args, EvalStatus&) { return std::cos(args[0].real); }

double eval_tan(Args args, EvalStatus& status) {
    const double v = args[0].real;
    if (std::abs(std::cos(v)) < k_eps) {
        status.fail("tan of an argument where cos is 0");
        return 0.0;
    }
    return std::tan(v);
}

double eval_asin(Args args, EvalStatus& status) {
    const double v = args[0].real;
    if (std::abs(v) > 1.0) {
        status.fail("argument of asin/acos outside [-1, 1]");
        return 0.0;
    }
    return std::asin(v);
}

double eval_acos(Args args, EvalStatus& status) {
    const double v = args[0].real;
    if (std::abs(v) > 1.0) {
        status.fail("argument of asin/acos outside [-1, 1]");
        return 0.0;
    }
    return std::acos(v);
}

double eval_atan(Args args, EvalStatus&) { return std::atan(args[0].real); }

double eval_abs(Args args, EvalStatus&) { return std::abs(args[0].real); }

double eval_sinh(Args args, EvalStatus&) { return std::sinh(args[0].real); }

double eval_cosh(Args args, EvalStatus&) { return std::cosh(args[0].real); }

double eval_tanh(Args args, EvalStatus&) { return std::tanh(args[0].real); }

/// -1, 0 or 1 (the reference always returns 1; docs/semantics.md).
double eval_sign(Args args, EvalStatus&) {
    const double v = args[0].real;
    return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

/// fmod of both arguments rounded half up, as the pmur002 copy of the reference.
double eval_mod(Args args, EvalStatus& status) {
    const double a = ops::round_half_up(args[0].real);
    const double b = ops::round_half_up(args[1].real);
    if (b == 0.0) {
        status.fail("modulo by zero");
        return 0.0;
    }
    return std::fmod(a, b);
}

double eval_max(Args args, EvalStatus&) {
    const double a = args[0].real;
    const double b = args[1].real;
    return a > b ? a : b;
}

double eval_min(Args args, EvalStatus&) {
    const double a = args[0].real;
    const double b = args[1].real;
    return a < b ? a : b;
}

/// atan2(y, x): the first argument is y; 0 at the origin.
double eval_atan2(Args args, EvalStatus&) {
    const double y = args[0].real;
    const double x = args[1].real;
    if (x == 0.0 && y == 0.0) {
        return 0.0;
    }
    return std::atan2(y, x);
}

double eval_ceil(Args args, EvalStatus&) { return std::ceil(args[0].real); }

double eval_floor(Args args, EvalStatus&) { return std::floor(args[0].real); }

/// Truncation toward 0.
double eval_int(Args args, EvalStatus&) { return std::trunc(args[0].real); }

/// Signed fractional part: x - int(x).
double eval_frac(Args args, EvalStatus&) {
    const double v = args[0].real;
    return v - std::trunc(v);
}

// Interval forms (docs/interval.md). Twin: glsl/library/iv_math.glsl. Monotone functions take
// their bounds' values (widened: libm is not promised to be monotone); the domain errors exclude
// the points they fail at, and fail for the whole box when no point is left.

using library::IntervalArgs;

Interval iv_sqrt(IntervalArgs args, IntervalStatus& status) { return iv::sqrt(args[0].real, status); }

Interval iv_exp(IntervalArgs args, IntervalStatus&) { return iv::exp(args[0].real); }

/// An increasing logarithm over the positive part of `a`.
template <class F> Interval positive_log(Interval a, IntervalStatus& status, F f) {
    if (!(a.hi > 0.0)) {
        status.fail("logarithm of a value <= 0");
        return iv::point(0.0);
    }
    const Interval r = iv::increasing(a, f);
    return {a.lo > 0.0 ? r.lo : -k_inf, r.hi};
}

Interval iv_log(IntervalArgs args, IntervalStatus& status) {
    return positive_log(args[0].real, status, [](double v) { return std::log(v); });
}

Interval iv_logd(IntervalArgs args, IntervalStatus& status) {
    return positive_log(args[0].real, status, [](double v) { return std::log10(v); });
}

Interval iv_sin(IntervalArgs args, IntervalStatus&) { return iv::sin(args[0].real); }

Interval iv_cos(IntervalArgs args, IntervalStatus&) { return iv::cos(args[0].real); }

/// Increasing on each branch between two poles; unknown across a pole.
Interval iv_tan(IntervalArgs args, IntervalStatus&) {
    const Interval a = args[0].real;
    const double half_pi = 0.5 * 3.14159265358979323846;
    if (!(std::floor((a.lo + half_pi) / (2.0 * half_pi)) ==
          std::floor((a.hi + half_pi) / (2.0 * half_pi)))) {
        return k_unknown_interval;
    }
    return iv::increasing(a, [](double v) { return std::tan(v); });
}

/// `a` clipped to [-1, 1], the domain of asin and acos; fails when nothing is left.
Interval unit_domain(Interval a, IntervalStatus& status) {
    if (a.lo > 1.0 || a.hi < -1.0) {
        status.fail("argument of asin/acos outside [-1, 1]");
        return iv::point(0.0);
    }
    return {std::max(a.lo, -1.0), std::min(a.hi, 1.0)};
}

Interval iv_asin(IntervalArgs args, IntervalStatus& status) {
    return iv::increasing(unit_domain(args[0].real, status),
                          [](double v) { return std::asin(v); });
}

Interval iv_acos(IntervalArgs args, IntervalStatus& status) {
    return iv::decreasing(unit_domain(args[0].real, status),
                          [](double v) { return std::acos(v); });
}

Interval iv_atan(IntervalArgs args, IntervalStatus&) {
    return iv::increasing(args[0].real, [](double v) { return std::atan(v); });
}

Interval iv_abs(IntervalArgs args, IntervalStatus&) { return iv::abs(args[0].real); }

Interval iv_sinh(IntervalArgs args, IntervalStatus&) {
    return iv::increasing(args[0].real, [](double v) { return std::sinh(v); });
}

/// Even, increasing in |v|.
Interval iv_cosh(IntervalArgs args, IntervalStatus&) {
    return iv::increasing(iv::abs(args[0].real), [](double v) { return std::cosh(v); });
}

Interval iv_tanh(IntervalArgs args, IntervalStatus&) {
    return iv::increasing(args[0].real, [](double v) { return std::tanh(v); });
}

double sign_of(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

Interval iv_sign(IntervalArgs args, IntervalStatus&) {
    return {sign_of(args[0].real.lo), sign_of(args[0].real.hi)};
}

/// fmod(ra, rb) of the rounded arguments: exact for single numbers; otherwise it has the sign of
/// ra, |fmod| <= |ra| and |fmod| <= |rb| - 1 (whole numbers).
Interval iv_mod(IntervalArgs args, IntervalStatus& status) {
    const Interval ra = iv::round_half_up(args[0].real);
    const Interval rb = iv::round_half_up(args[1].real);
    if (rb.lo == 0.0 && rb.hi == 0.0) {
        status.fail("modulo by zero");
        return iv::point(0.0);
    }
    if (iv::is_point(ra) && iv::is_point(rb)) {
        return iv::point(std::fmod(ra.lo, rb.lo));
    }
    const double limit = std::max(std::abs(rb.lo), std::abs(rb.hi)) - 1.0;
    return {ra.lo >= 0.0 ? 0.0 : std::max(ra.lo, -limit), ra.hi <= 0.0 ? 0.0 : std::min(ra.hi, limit)};
}

Interval iv_max(IntervalArgs args, IntervalStatus&) {
    return iv::max(args[0].real, args[1].real);
}

Interval iv_min(IntervalArgs args, IntervalStatus&) {
    return iv::min(args[0].real, args[1].real);
}

/// The angle of a rectangle that holds neither the origin nor a point of the cut (x < 0, y = 0)
/// lies between the angles of its corners; otherwise [-pi, pi] (0 at the origin included).
Interval iv_atan2(IntervalArgs args, IntervalStatus&) {
    const Interval y = args[0].real;
    const Interval x = args[1].real;
    const double pi = 3.14159265358979323846;
    if (iv::is_point(y) && iv::is_point(x)) {
        EvalStatus unused;
        const ArgValue point_args[] = {{y.lo, nullptr, 0}, {x.lo, nullptr, 0}};
        return iv::point(eval_atan2(point_args, unused));
    }
    if (y.lo <= 0.0 && y.hi >= 0.0 && x.lo <= 0.0) {
        return {-pi, pi};
    }
    const double corners[] = {std::atan2(y.lo, x.lo), std::atan2(y.lo, x.hi),
                              std::atan2(y.hi, x.lo), std::atan2(y.hi, x.hi)};
    Interval r{k_inf, -k_inf};
    for (const double c : corners) {
        if (std::isnan(c)) {
            return {-pi, pi};
        }
        r = iv::hull(r, iv::point(c));
    }
    const Interval w = iv::widen(r);
    return {std::max(w.lo, -pi), std::min(w.hi, pi)};
}

Interval iv_ceil(IntervalArgs args, IntervalStatus&) {
    return {std::ceil(args[0].real.lo), std::ceil(args[0].real.hi)};
}

Interval iv_floor(IntervalArgs args, IntervalStatus&) {
    return {std::floor(args[0].real.lo), std::floor(args[0].real.hi)};
}

Interval iv_int(IntervalArgs args, IntervalStatus&) {
    return {std::trunc(args[0].real.lo), std::trunc(args[0].real.hi)};
}

/// v - int(v): monotone where int(v) is the same for the whole interval, else within (-1, 1)
/// with the sign of v.
Interval iv_frac(IntervalArgs args, IntervalStatus&) {
    const Interval a = args[0].real;
    if (std::trunc(a.lo) == std::trunc(a.hi) && std::isfinite(a.lo)) {
        return iv::sub(a, iv::point(std::trunc(a.lo)));
    }
    return {a.lo >= 0.0 ? 0.0 : -1.0, a.hi <= 0.0 ? 0.0 : 1.0};
}

constexpr ParamSpec k_one[] = {k_real};
constexpr ParamSpec k_two[] = {k_real, k_real};

constexpr BuiltinGroup k_group = BuiltinGroup::Builtin;

constexpr Builtin k_rows[] = {
    {"sqrt", "sqrt", k_group, k_one, eval_sqrt, "hf_sqrt", "math.glsl", "",
     iv_sqrt, "iv_math.glsl", ""},
    {"exp", "exp", k_group, k_one, eval_exp, "hf_exp", "math.glsl", "",
     iv_exp, "iv_math.glsl", ""},
    {"log", "log", k_group, k_one, eval_log, "hf_log", "math.glsl", "",
     iv_log, "iv_math.glsl", ""},
    {"logd", "logd", k_group, k_one, eval_logd, "hf_logd", "math.glsl", "",
     iv_logd, "iv_math.glsl", ""},
    {"sin", "sin", k_group, k_one, eval_sin, "hf_sin", "math.glsl", "",
     iv_sin, "iv_math.glsl", ""},
    {"cos", "cos", k_group, k_one, eval_cos, "hf_cos", "math.glsl", "",
     iv_cos, "iv_math.glsl", ""},
    {"tan", "tan", k_group, k_one, eval_tan, "hf_tan", "math.glsl", "",
     iv_tan, "iv_math.glsl", ""},
    {"asin", "asin", k_group, k_one, eval_asin, "hf_asin", "math.glsl", "",
     iv_asin, "iv_math.glsl", ""},
    {"acos", "acos", k_group, k_one, eval_acos, "hf_acos", "math.glsl", "",
     iv_acos, "iv_math.glsl", ""},
    {"atan", "atan", k_group, k_one, eval_atan, "hf_atan", "math.glsl", "",
     iv_atan, "iv_math.glsl", ""},
    {"abs", "abs", k_group, k_one, eval_abs, "hf_abs", "math.glsl", "",
     iv_abs, "iv_math.glsl", ""},
    {"sinh", "sinh", k_group, k_one, eval_sinh, "hf_sinh", "math.glsl", "",
     iv_sinh, "iv_math.glsl", ""},
    {"cosh", "cosh", k_group, k_one, eval_cosh, "hf_cosh", "math.glsl", "",
     iv_cosh, "iv_math.glsl", ""},
    {"tanh", "tanh", k_group, k_one, eval_tanh, "hf_tanh", "math.glsl", "",
     iv_tanh, "iv_math.glsl", ""},
    {"sign", "sign", k_group, k_one, eval_sign, "hf_sign", "math.glsl", "",
     iv_sign, "iv_math.glsl", ""},
    {"mod", "mod", k_group, k_two, eval_mod, "hf_mod", "math.glsl", "",
     iv_mod, "iv_math.glsl", ""},
    {"max", "max", k_group, k_two, eval_max, "hf_max", "math.glsl", "",
     iv_max, "iv_math.glsl", ""},
    {"min", "min", k_group, k_two, eval_min, "hf_min", "math.glsl", "",
     iv_min, "iv_math.glsl", ""},
    {"atan2", "atan2", k_group, k_two, eval_atan2, "hf_atan2", "math.glsl", "",
     iv_atan2, "iv_math.glsl", ""},
    {"ceil", "ceil", k_group, k_one, eval_ceil, "hf_ceil", "math.glsl", "",
     iv_ceil, "iv_math.glsl", ""},
    {"floor", "floor", k_group, k_one, eval_floor, "hf_floor", "math.glsl", "",
     iv_floor, "iv_math.glsl", ""},
    {"int", "int", k_group, k_one, eval_int, "hf_int", "math.glsl", "",
     iv_int, "iv_math.glsl", ""},
    {"frac", "frac", k_group, k_one, eval_frac, "hf_frac", "math.glsl", "",
     iv_frac, "iv_math.glsl", ""},
};

} // namespace

std::span<const Builtin> math_builtins() { return k_rows; }

} // namespace hf
