// Evaluator::interval and hf_model_interval: the interface (docs/interval.md).

#include <cmath>

#include <gtest/gtest.h>

#include "tests/frontend/test_util.hpp"

namespace hf {
namespace {

using test::compile_text;

const char* const k_sphere = "my_model(x[3], a[1]) { my_model = 25 - x[1]^2 - x[2]^2 - x[3]^2; }\n";

TEST(IntervalInterface, CountsItsCallsApartFromValue) {
    const CompileResult result = compile_text(k_sphere);
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    evaluator.interval(glm::dvec3(-1.0), glm::dvec3(1.0));
    evaluator.interval(glm::dvec3(0.0), glm::dvec3(0.5));
    evaluator.value(glm::dvec3(0.0));
    EXPECT_EQ(evaluator.interval_count(), 2);
    EXPECT_EQ(evaluator.evaluation_count(), 1);
}

TEST(IntervalInterface, ContainsThePointValues) {
    const CompileResult result = compile_text(k_sphere);
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    const Interval bounds = evaluator.interval(glm::dvec3(1.0, 2.0, -3.0), glm::dvec3(2.0, 4.0, 0.0));
    EXPECT_LE(bounds.lo, bounds.hi);
    for (const glm::dvec3 p : {glm::dvec3(1.0, 2.0, -3.0), glm::dvec3(2.0, 4.0, 0.0),
                               glm::dvec3(1.5, 3.0, -1.5)}) {
        const double value = evaluator.value(p);
        EXPECT_LE(bounds.lo, value);
        EXPECT_GE(bounds.hi, value);
    }
}

TEST(IntervalInterface, GlslDefinesTheIntervalFunction) {
    const CompileResult result = compile_text(k_sphere, true);
    ASSERT_TRUE(result.ok);
    EXPECT_NE(result.glsl.find("vec2 hf_model_interval(vec3 box_min, vec3 box_max) {"),
              std::string::npos);
}

} // namespace
} // namespace hf
