#pragma once
// Run-time rules shared by the CPU evaluator and the library implementations. Every function
// here has a line-for-line twin in glsl/library/core.glsl; change both together.
//
// Run-time error policy (docs/semantics.md): any run-time error (division by |d| < EPS, sqrt or
// log of a value out of domain, index out of range, reading an unassigned value, the loop cap)
// makes the whole evaluation fail. A failed evaluation has no value: the CPU evaluator returns
// NaN (and `hf2glsl --eval` prints `error`, as the reference tools do), hf_model returns NaN and
// sets hf_failed. Renderers treat a failed point as outside the solid.

#include <cmath>

namespace hf {

/// EPS of the reference interpreter (int_global.c: 0.1e-5).
inline constexpr double k_eps = 1e-6;
/// Value most primitives return for a point array that does not have 3 elements or for
/// degenerate parameters (LIBRARY.md section 0).
inline constexpr double k_sentinel = -1111111111111.0;
/// Total `while` iterations one evaluation may run (all loops of all objects together) before
/// it fails; the GLSL side uses the same number (HF_LOOP_CAP). Below 65535: llvmpipe ends any
/// GLSL loop after 65535 iterations on its own (LP_MAX_TGSI_LOOP_ITERATIONS), silently, with
/// whatever values the loop had reached, so the budget must run out first.
inline constexpr int k_loop_cap = 65000;

/// One argument value passed to a built-in: a real, or an array (pointer and length).
struct ArgValue {
    double real = 0.0;
    double* data = nullptr;
    int length = 0;
};

/// Collects the first run-time error of one evaluation. `error` is a static string.
struct EvalStatus {
    const char* error = nullptr;
    void fail(const char* message) {
        if (error == nullptr) {
            error = message;
        }
    }
    bool failed() const { return error != nullptr; }
};

namespace ops {

// The rules the evaluators' loops call for every operation are inline.

/// The reference's HF_round: round half up (c = ceil(d); c - d > 0.5 ? c - 1 : c).
inline double round_half_up(double d) {
    const double c = std::ceil(d);
    return (c - d > 0.5) ? c - 1.0 : c;
}
/// a / b; fails with "division by zero" when |b| < EPS.
double divide(double a, double b, EvalStatus& status);
/// a ^ b with the reference's rules (LIBRARY.md section 1).
double power(double a, double b, EvalStatus& status);

// The R-functions f1 + f2 +- sqrt(f1^2 + f2^2) cancel catastrophically when the sum and the
// root nearly cancel (far from a surface, in float on the GPU). Where they would, the same
// value is computed as -2 f1 f2 / (root - sum) (union) or 2 f1 f2 / (sum + root)
// (intersection): (sum + root)(root - sum) = -2 f1 f2, and the denominators add two numbers
// of the same sign.
/// R-function union, intersection (also @), subtraction with alpha = 0.
inline double set_union(double f1, double f2) {
    const double sum = f1 + f2;
    const double root = std::sqrt(f1 * f1 + f2 * f2);
    return sum >= 0.0 ? sum + root : -2.0 * f1 * f2 / (root - sum);
}
inline double set_intersection(double f1, double f2) {
    const double sum = f1 + f2;
    const double root = std::sqrt(f1 * f1 + f2 * f2);
    return sum <= 0.0 ? sum - root : 2.0 * f1 * f2 / (sum + root);
}
inline double set_subtraction(double f1, double f2) { return set_intersection(f1, -f2); }
/// Truth of a condition value: |v| >= EPS.
inline bool truthy(double v) { return std::abs(v) >= k_eps; }
/// Relational operators as the reference computes them (1 or 0); `=` and `/=` use EPS.
double equal(double a, double b);
double not_equal(double a, double b);

} // namespace ops
} // namespace hf
