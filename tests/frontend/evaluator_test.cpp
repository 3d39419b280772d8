#include <cmath>

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace hf {
namespace {

using test::compile_text;
using test::eval_body;

// Body, point, expected value (NaN: the evaluation must fail), what it shows.
struct EvalCase {
    const char* body;
    glm::dvec3 p;
    double expected;
    const char* shows;
};

class Evaluation : public ::testing::TestWithParam<EvalCase> {};

TEST_P(Evaluation, Value) {
    const EvalCase& c = GetParam();
    const double value = eval_body(c.body, c.p);
    if (std::isnan(c.expected)) {
        EXPECT_TRUE(std::isnan(value)) << c.shows << ": got " << value;
    } else {
        EXPECT_NEAR(value, c.expected, 1e-9) << c.shows;
    }
}

const double k_fails = std::nan("");

INSTANTIATE_TEST_SUITE_P(
    Evaluator, Evaluation,
    ::testing::Values(
        EvalCase{"my_model = x[1] + 2 * x[2] + 3 * x[3];", {1, 2, 3}, 14, "x[1..3] are X, Y, Z"},
        EvalCase{"my_model = 25 - x[1]^2 - x[2]^2 - x[3]^2;", {3, 4, 0}, 0, "a sphere by formula"},
        EvalCase{"my_model = 1 / x[1];", {0, 0, 0}, k_fails, "division by zero fails"},
        EvalCase{"my_model = 1 / x[1];", {1e-7, 0, 0}, k_fails, "division by |d| < 1e-6 fails"},
        EvalCase{"my_model = 1 / x[1];", {2e-6, 0, 0}, 5e5, "division just above EPS works"},
        EvalCase{"my_model = sqrt(x[1]);", {-1, 0, 0}, k_fails, "sqrt of a negative fails"},
        EvalCase{"my_model = log(x[1]);", {0, 0, 0}, k_fails, "log of 0 fails"},
        EvalCase{"my_model = x[1] ^ 0.5;", {-4, 0, 0}, k_fails, "negative to a real power fails"},
        EvalCase{"my_model = x[1] ^ -1;", {0, 0, 0}, k_fails, "0 to a negative power fails"},
        EvalCase{"my_model = x[1] ^ 2.5;", {0, 0, 0}, 0, "0 to a positive power is 0"},
        EvalCase{"my_model = x[1] ^ 3;", {-2, 0, 0}, -8, "integer power of a negative"},
        EvalCase{"my_model = x[1] ^ -2;", {2, 0, 0}, 0.25, "negative integer power"},
        EvalCase{"i = 0; while 1 loop i = i + 1; endloop; my_model = i;", {0, 0, 0}, k_fails,
                 "an endless loop stops at the cap and fails"},
        EvalCase{"i = 0; while i < 65000 loop i = i + 1; endloop; my_model = i;", {0, 0, 0},
                 65000, "65000 iterations are within the cap"},
        EvalCase{"i = 0; while i < 65001 loop i = i + 1; endloop; my_model = i;", {0, 0, 0},
                 k_fails, "65001 iterations are past the cap"},
        EvalCase{"if x[1] > 0 then t = 1; endif; my_model = t;", {1, 0, 0}, 1,
                 "assigned in the taken branch"},
        EvalCase{"if x[1] > 0 then t = 1; endif; my_model = t;", {-1, 0, 0}, k_fails,
                 "reading a variable assigned only in an untaken branch fails"},
        EvalCase{"if x[1] > 0 then t = 1; else t = 2; endif; my_model = t;", {-1, 0, 0}, 2,
                 "assigned in both branches"},
        EvalCase{"array v[3]; v[1] = 1; my_model = v[2];", {0, 0, 0}, k_fails,
                 "reading an unassigned element fails"},
        EvalCase{"array v[3]; i = 1; while i <= 3 loop v[i] = i * 10; i = i + 1; endloop;\n"
                 "my_model = v[3];",
                 {0, 0, 0}, 30, "elements assigned in a loop"},
        EvalCase{"array v[3]; v = [1, 2, 3]; i = 4; my_model = v[i];", {0, 0, 0}, k_fails,
                 "a computed index out of range fails"},
        EvalCase{"array v[3]; v = [1, 2, 3]; my_model = v[1.5];", {0, 0, 0}, 2,
                 "indices round half up"},
        EvalCase{"array v[3]; v = [1, 2, 3]; my_model = v[2.49];", {0, 0, 0}, 2,
                 "indices round to nearest"},
        EvalCase{"array v[2]; v = [-1.5, +2]; my_model = v[1] * v[2];", {0, 0, 0}, -3,
                 "signed literals in lists"},
        EvalCase{"array xt[3]; xt[1] = x[1]; xt[2] = x[2]; xt[3] = x[3];\n"
                 "my_model = xt[1] + hfShift3D(xt, 1, 0, 0);",
                 {5, 0, 0}, 5, "operands are evaluated right to left (the shift happens first)"},
        EvalCase{"array xt[3]; xt[1] = x[1]; xt[2] = x[2]; xt[3] = x[3];\n"
                 "my_model = hfShift3D(xt, 1, 0, 0) + xt[1];",
                 {5, 0, 0}, 6, "the left operand sees the array before the shift"},
        EvalCase{"d = hfShift3D(x, 0, 2, 0); my_model = x[2];", {0, 5, 0}, 3,
                 "a transformation may change x itself"},
        EvalCase{"my_model = max(x[1], x[2]) - min(x[1], x[2]) + atan2(0, -1);", {1, 3, 0},
                 2 + 3.14159265358979, "two-argument built-ins"},
        EvalCase{"my_model = ~x[1];", {2, 0, 0}, -2, "~ negates"}));

TEST(Evaluator, ReportsTheFailure) {
    const auto result = compile_text("my_model(x[3], a[1]) { my_model = 1 / x[1]; }");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    EXPECT_TRUE(std::isnan(evaluator.value({0, 0, 0})));
    ASSERT_NE(evaluator.last_error(), nullptr);
    EXPECT_STREQ(evaluator.last_error(), "division by zero");
    EXPECT_EQ(evaluator.value({2, 0, 0}), 0.5);
    EXPECT_EQ(evaluator.last_error(), nullptr);
}

// docs/language.md, "Infinity and NaN": overflow gives a value; a NaN from arithmetic is not a
// run-time error (evaluation goes on, and a comparison with NaN is false) but gives no value.
TEST(Evaluator, InfinityIsAValueAndArithmeticNanIsNone) {
    const auto result = compile_text("my_model(x[3], a[1]) {\n"
                                     "  big = exp(1000);\n"
                                     "  if x[1] > 0 then f = x[1] * big; else f = 0 * big; endif;\n"
                                     "  my_model = f; }");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    EXPECT_EQ(evaluator.value({1, 0, 0}), INFINITY);
    EXPECT_TRUE(std::isnan(evaluator.value({-1, 0, 0})));
    EXPECT_EQ(evaluator.last_error(), nullptr);
    EXPECT_EQ(eval_body("f = exp(1000) - exp(1000);\n"
                        "if f > 0 or f <= 0 then t = 1; else t = 2; endif;\n"
                        "my_model = t;"),
              2.0);
}

TEST(Evaluator, ObjectCallsReceiveCopies) {
    const auto result = compile_text("inner(x[3], a[1]) { d = hfShift3D(x, 1, 0, 0); "
                                     "inner = x[1]; }\n"
                                     "my_model(x[3], a[1]) { v = inner(x, a); "
                                     "my_model = x[1] + v; }\n");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    EXPECT_EQ(evaluator.value({5, 0, 0}), 9.0); // inner sees 4; the caller's x stays 5
}

TEST(Evaluator, ObjectCallWithArrays) {
    const auto result = compile_text("ball(x[3], a[1]) { ball = a[1]^2 - x[1]^2 - x[2]^2 - "
                                     "x[3]^2; }\n"
                                     "my_model(x[3], a[1]) { array r[1], p[3]; r[1] = 2; "
                                     "p = [1, 0, 0]; my_model = ball(p, r); }\n");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    EXPECT_EQ(evaluator.value({0, 0, 0}), 3.0);
}

TEST(Evaluator, ParametersFillA) {
    const auto result = compile_text("my_model(x[3], a[3]) { my_model = a[1] + 10 * a[2] + "
                                     "100 * a[3]; }");
    ASSERT_TRUE(result.ok);
    EXPECT_EQ(Evaluator(result.program, {1, 2}).value({0, 0, 0}), 21.0); // a[3] defaults to 0
    EXPECT_EQ(Evaluator(result.program, {1, 2, 3, 4}).value({0, 0, 0}), 321.0);
}

TEST(Evaluator, LongerPointArrayHasZerosAfterZ) {
    const auto result = compile_text("my_model(x[4], a[1]) { my_model = x[3] + x[4]; }");
    ASSERT_TRUE(result.ok);
    EXPECT_EQ(Evaluator(result.program, {}).value({1, 2, 3}), 3.0);
}

TEST(Evaluator, CentralDifferenceGradient) {
    const auto result = compile_text("my_model(x[3], a[1]) { my_model = 25 - x[1]^2 - x[2]^2 - "
                                     "x[3]^2; }");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    const glm::dvec3 g = evaluator.gradient({1, 2, 3});
    EXPECT_NEAR(g.x, -2, 1e-6);
    EXPECT_NEAR(g.y, -4, 1e-6);
    EXPECT_NEAR(g.z, -6, 1e-6);
    EXPECT_EQ(evaluator.evaluation_count(), 6);
}

TEST(Evaluator, CopiesAreIndependent) {
    const auto result = compile_text("my_model(x[3], a[1]) { t = x[1] * 2; my_model = t; }");
    ASSERT_TRUE(result.ok);
    Evaluator first(result.program, {});
    Evaluator second(first);
    EXPECT_EQ(first.value({1, 0, 0}), 2.0);
    EXPECT_EQ(second.value({3, 0, 0}), 6.0);
    EXPECT_EQ(first.value({1, 0, 0}), 2.0);
}

} // namespace
} // namespace hf
