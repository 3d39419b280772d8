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

constexpr ParamSpec k_one[] = {k_real};
constexpr ParamSpec k_two[] = {k_real, k_real};

constexpr BuiltinGroup k_group = BuiltinGroup::Builtin;

constexpr Builtin k_rows[] = {
    {"sqrt", "sqrt", k_group, k_one, eval_sqrt, "hf_sqrt", "math.glsl", ""},
    {"exp", "exp", k_group, k_one, eval_exp, "hf_exp", "math.glsl", ""},
    {"log", "log", k_group, k_one, eval_log, "hf_log", "math.glsl", ""},
    {"logd", "logd", k_group, k_one, eval_logd, "hf_logd", "math.glsl", ""},
    {"sin", "sin", k_group, k_one, eval_sin, "hf_sin", "math.glsl", ""},
    {"cos", "cos", k_group, k_one, eval_cos, "hf_cos", "math.glsl", ""},
    {"tan", "tan", k_group, k_one, eval_tan, "hf_tan", "math.glsl", ""},
    {"asin", "asin", k_group, k_one, eval_asin, "hf_asin", "math.glsl", ""},
    {"acos", "acos", k_group, k_one, eval_acos, "hf_acos", "math.glsl", ""},
    {"atan", "atan", k_group, k_one, eval_atan, "hf_atan", "math.glsl", ""},
    {"abs", "abs", k_group, k_one, eval_abs, "hf_abs", "math.glsl", ""},
    {"sinh", "sinh", k_group, k_one, eval_sinh, "hf_sinh", "math.glsl", ""},
    {"cosh", "cosh", k_group, k_one, eval_cosh, "hf_cosh", "math.glsl", ""},
    {"tanh", "tanh", k_group, k_one, eval_tanh, "hf_tanh", "math.glsl", ""},
    {"sign", "sign", k_group, k_one, eval_sign, "hf_sign", "math.glsl", ""},
    {"mod", "mod", k_group, k_two, eval_mod, "hf_mod", "math.glsl", ""},
    {"max", "max", k_group, k_two, eval_max, "hf_max", "math.glsl", ""},
    {"min", "min", k_group, k_two, eval_min, "hf_min", "math.glsl", ""},
    {"atan2", "atan2", k_group, k_two, eval_atan2, "hf_atan2", "math.glsl", ""},
    {"ceil", "ceil", k_group, k_one, eval_ceil, "hf_ceil", "math.glsl", ""},
    {"floor", "floor", k_group, k_one, eval_floor, "hf_floor", "math.glsl", ""},
    {"int", "int", k_group, k_one, eval_int, "hf_int", "math.glsl", ""},
    {"frac", "frac", k_group, k_one, eval_frac, "hf_frac", "math.glsl", ""},
};

} // namespace

std::span<const Builtin> math_builtins() { return k_rows; }

} // namespace hf
