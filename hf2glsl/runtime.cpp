// Run-time rules of the reference interpreter (int_calc.c). Twin: glsl/library/core.glsl.

#include "hf2glsl/runtime.hpp"

namespace hf::ops {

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

double equal(double a, double b) { return std::abs(a - b) < k_eps ? 1.0 : 0.0; }

double not_equal(double a, double b) { return std::abs(a - b) >= k_eps ? 1.0 : 0.0; }

} // namespace hf::ops
