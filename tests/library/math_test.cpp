// LIBRARY.md section 1: the run-time operators (hf2glsl/runtime.hpp) and the built-in functions.
// Expected values are worked out by hand from the formulas.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <string>

#include "hf2glsl/runtime.hpp"
#include "library_case.hpp"

namespace hf::testing {
namespace {

constexpr double k_pi = std::numbers::pi;

// --- operators -----------------------------------------------------------------------------

enum class Op {
    RoundHalfUp,
    Divide,
    Power,
    Union,
    Intersection,
    Subtraction,
    Truthy,
    Equal,
    NotEqual
};

/// One operator applied to (a, b) (RoundHalfUp and Truthy ignore b).
struct OpCase {
    Op op;
    double a;
    double b;
    double expected;
    const char* error = nullptr;
};

double apply(Op op, double a, double b, EvalStatus& status) {
    switch (op) {
    case Op::RoundHalfUp:
        return ops::round_half_up(a);
    case Op::Divide:
        return ops::divide(a, b, status);
    case Op::Power:
        return ops::power(a, b, status);
    case Op::Union:
        return ops::set_union(a, b);
    case Op::Intersection:
        return ops::set_intersection(a, b);
    case Op::Subtraction:
        return ops::set_subtraction(a, b);
    case Op::Truthy:
        return ops::truthy(a) ? 1.0 : 0.0;
    case Op::Equal:
        return ops::equal(a, b);
    case Op::NotEqual:
        return ops::not_equal(a, b);
    }
    return 0.0;
}

const OpCase k_op_cases[] = {
    {Op::RoundHalfUp, 2.5, 0, 3.0},
    {Op::RoundHalfUp, -2.5, 0, -2.0},
    {Op::RoundHalfUp, 2.4, 0, 2.0},
    {Op::RoundHalfUp, -2.6, 0, -3.0},
    {Op::Divide, 1, 4, 0.25},
    {Op::Divide, 1, -2e-6, -5e5},
    {Op::Divide, 1, 1e-7, 0.0, "division by zero"},
    {Op::Power, 2, 10, 1024.0},
    {Op::Power, 2, -2, 0.25},
    {Op::Power, -2, 3, -8.0},
    {Op::Power, -2, 2, 4.0},
    {Op::Power, 3, 0, 1.0},
    // b - floor(b) < EPS counts as whole (n = 3); just below a whole number is a real power.
    {Op::Power, 2, 3.0000001, 8.0},
    {Op::Power, 2, 2.9999999, 8.0 * std::exp2(-1e-7)},
    {Op::Power, 2, 0.5, std::sqrt(2.0)},
    // Exponentiation by squaring: a huge whole exponent takes ~50 steps.
    {Op::Power, -1, 1e15, 1.0},
    {Op::Power, -1, 1e15 + 1, -1.0},
    {Op::Power, 0, 2, 0.0},
    {Op::Power, 0, 0, 0.0, "zero to a negative or zero power"},
    {Op::Power, 0, -1, 0.0, "zero to a negative or zero power"},
    {Op::Power, -2, 0.5, 0.0, "negative value to a real power"},
    // A negative whole power is the plain reciprocal, as in the reference.
    {Op::Power, 0.001, -3, 1e9},
    {Op::Power, 1e-5, -100, 0.0, "division by zero"},
    {Op::Union, 1, 2, 3.0 + std::sqrt(5.0)},
    {Op::Intersection, 1, 2, 3.0 - std::sqrt(5.0)},
    {Op::Subtraction, 1, 2, -1.0 - std::sqrt(5.0)},
    {Op::Truthy, 1e-6, 0, 1.0},
    {Op::Truthy, -9e-7, 0, 0.0},
    {Op::Equal, 1, 1 + 5e-7, 1.0},
    {Op::Equal, 1, 1.1, 0.0},
    {Op::NotEqual, 1, 1 + 5e-7, 0.0},
    {Op::NotEqual, 1, 1.1, 1.0},
};

TEST(RuntimeOps, Table) {
    for (std::size_t i = 0; i < std::size(k_op_cases); ++i) {
        const OpCase& c = k_op_cases[i];
        SCOPED_TRACE("operator case " + std::to_string(i) + ": a = " + std::to_string(c.a) +
                     ", b = " + std::to_string(c.b));
        EvalStatus status;
        const double value = apply(c.op, c.a, c.b, status);
        if (c.error != nullptr) {
            ASSERT_TRUE(status.failed()) << "value " << value;
            EXPECT_STREQ(status.error, c.error);
        } else {
            ASSERT_FALSE(status.failed()) << status.error;
            EXPECT_NEAR(value, c.expected, 1e-12 * std::max(1.0, std::abs(c.expected)));
        }
    }
}

TEST(RuntimeOps, FirstErrorWins) {
    EvalStatus status;
    ops::divide(1, 0, status);
    ops::power(-2, 0.5, status);
    EXPECT_STREQ(status.error, "division by zero");
}

// --- built-in functions ----------------------------------------------------------------------

const LibraryCase k_cases[] = {
    value_case("sqrt", {real(4)}, 2.0),
    value_case("sqrt", {real(0)}, 0.0),
    error_case("sqrt", {real(-1)}, "square root of a negative value"),
    value_case("exp", {real(1)}, std::numbers::e),
    value_case("exp", {real(0)}, 1.0),
    value_case("log", {real(std::numbers::e)}, 1.0),
    error_case("log", {real(0)}, "logarithm of a value <= 0"),
    error_case("log", {real(-1)}, "logarithm of a value <= 0"),
    value_case("logd", {real(1000)}, 3.0),
    error_case("logd", {real(0)}, "logarithm of a value <= 0"),
    value_case("sin", {real(k_pi / 6)}, 0.5),
    value_case("cos", {real(k_pi / 3)}, 0.5),
    value_case("tan", {real(k_pi / 4)}, 1.0),
    error_case("tan", {real(k_pi / 2)}, "tan of an argument where cos is 0"),
    value_case("asin", {real(1)}, k_pi / 2),
    error_case("asin", {real(1.5)}, "argument of asin/acos outside [-1, 1]"),
    value_case("acos", {real(-1)}, k_pi),
    error_case("acos", {real(-1.0001)}, "argument of asin/acos outside [-1, 1]"),
    value_case("atan", {real(1)}, k_pi / 4),
    value_case("abs", {real(-3.5)}, 3.5),
    value_case("sinh", {real(1)}, (std::numbers::e - 1 / std::numbers::e) / 2),
    value_case("cosh", {real(1)}, (std::numbers::e + 1 / std::numbers::e) / 2),
    value_case("tanh", {real(0.5)}, (std::numbers::e - 1) / (std::numbers::e + 1)),
    value_case("sign", {real(-2)}, -1.0),
    value_case("sign", {real(0)}, 0.0),
    value_case("sign", {real(3)}, 1.0),
    value_case("mod", {real(7), real(3)}, 1.0),
    value_case("mod", {real(-7), real(3)}, -1.0),
    value_case("mod", {real(7.6), real(3)}, 2.0),
    value_case("mod", {real(2.5), real(2)}, 1.0),
    error_case("mod", {real(5), real(0.4)}, "modulo by zero"),
    error_case("mod", {real(5), real(-0.5)}, "modulo by zero"),
    value_case("max", {real(2), real(3)}, 3.0),
    value_case("max", {real(-2), real(-3)}, -2.0),
    value_case("min", {real(2), real(3)}, 2.0),
    value_case("atan2", {real(1), real(0)}, k_pi / 2),
    value_case("atan2", {real(0), real(-1)}, k_pi),
    value_case("atan2", {real(0), real(0)}, 0.0),
    value_case("ceil", {real(1.2)}, 2.0),
    value_case("ceil", {real(-1.2)}, -1.0),
    value_case("floor", {real(-1.2)}, -2.0),
    value_case("int", {real(-1.7)}, -1.0),
    value_case("int", {real(1.7)}, 1.0),
    value_case("frac", {real(-1.25)}, -0.25),
    value_case("frac", {real(2.75)}, 0.75),
};

class MathTest : public ::testing::TestWithParam<LibraryCase> {};

TEST_P(MathTest, Value) { check_case(GetParam()); }

/// The interval form contains the point values around the same arguments (docs/interval.md).
TEST_P(MathTest, IntervalFormContainsPointValues) { check_interval_forms(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Table, MathTest, ::testing::ValuesIn(k_cases), case_name);

} // namespace
} // namespace hf::testing
