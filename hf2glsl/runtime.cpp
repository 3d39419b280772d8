// Run-time rules of the reference interpreter (int_calc.c). Twin: glsl/library/core.glsl.

#include "hf2glsl/runtime.hpp"

namespace hf::ops {

double round_half_up(double d) {
    const double c = std::ceil(d);
    return (c - d > 0.5) ? c - 1.0 : c;
}

double divide(double a, double b, EvalStatus& status) {
    if (std::abs(b) < k_eps) {
        status.fail("division by zero");
        return 0.0;
    }
    return a / b;
}

namespace {

/// base^n for a whole number n >= 0, by squaring: at most about 1100 steps for any double n. Up
/// to n = 4 the same products written out, as the GLSL twin does (it avoids a loop there).
double whole_power(double base, double n) {
    if (n <= 4.0) {
        return n == 0.0   ? 1.0
               : n == 1.0 ? base
               : n == 2.0 ? base * base
               : n == 3.0 ? base * (base * base)
                          : (base * base) * (base * base);
    }
    double result = 1.0;
    while (n > 0.0) {
        const double half = std::floor(n * 0.5);
        if (n - 2.0 * half > 0.5) {
            result *= base;
        }
        base *= base;
        n = half;
    }
    return result;
}

} // namespace

double power(double a, double b, EvalStatus& status) {
    if (std::abs(a) < k_eps) {
        if (b <= k_eps) {
            status.fail("zero to a negative or zero power");
        }
        return 0.0;
    }
    if (b - std::floor(b) < k_eps) {
        const double value = whole_power(a, round_half_up(std::abs(b)));
        if (b >= 0.0) {
            return value;
        }
        // The reference takes the plain reciprocal (0.001 ^ -3 is 1e9); only an underflow to
        // exactly 0 has no value.
        if (value == 0.0) {
            status.fail("division by zero");
            return 0.0;
        }
        return 1.0 / value;
    }
    if (a < 0.0) {
        status.fail("negative value to a real power");
        return 0.0;
    }
    return std::exp(b * std::log(a));
}

// The R-functions f1 + f2 +- sqrt(f1^2 + f2^2) cancel catastrophically when the sum and the
// root nearly cancel (far from a surface, in float on the GPU). Where they would, the same
// value is computed as -2 f1 f2 / (root - sum) (union) or 2 f1 f2 / (sum + root)
// (intersection): (sum + root)(root - sum) = -2 f1 f2, and the denominators add two numbers
// of the same sign.
double set_union(double f1, double f2) {
    const double sum = f1 + f2;
    const double root = std::sqrt(f1 * f1 + f2 * f2);
    return sum >= 0.0 ? sum + root : -2.0 * f1 * f2 / (root - sum);
}

double set_intersection(double f1, double f2) {
    const double sum = f1 + f2;
    const double root = std::sqrt(f1 * f1 + f2 * f2);
    return sum <= 0.0 ? sum - root : 2.0 * f1 * f2 / (sum + root);
}

double set_subtraction(double f1, double f2) { return set_intersection(f1, -f2); }

bool truthy(double v) { return std::abs(v) >= k_eps; }

double equal(double a, double b) { return std::abs(a - b) < k_eps ? 1.0 : 0.0; }

double not_equal(double a, double b) { return std::abs(a - b) >= k_eps ? 1.0 : 0.0; }

} // namespace hf::ops
