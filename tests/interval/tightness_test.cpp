// How tight interval forms are where it decides the marching's cost (docs/interval.md). Each
// bound here fails on the looser form it replaced.

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/evaluator.hpp"
#include "tests/frontend/test_util.hpp"

namespace hf {
namespace {

using test::compile_text;

/// A right triangle with legs `leg` in the plane z = 0 and kernel sharpness S = 2.5, T = 0.
std::string triangle_model(double leg) {
    const std::string l = std::to_string(leg);
    return "my_model(x[3], a[1])\n{\n  array v[9], sv[1];\n  v = [0, 0, 0, " + l + ", 0, 0, 0, " +
           l + ", 0];\n  sv = [2.5];\n  my_model = hfConvTriangle(x, v, sv, 0);\n}\n";
}

// A box 0.2 on a side centred 0.3 above a triangle: over a triangle of any size the kernel's
// integral is at most its integral over the whole plane, pi / (S^2 (1 + S^2 d^2)) at the least
// height d (0.3 less the box's half-diagonal), and its slope the plane's integral of |k'|; the
// old bounds (area times the kernel at the least distance, and area times the kernel's largest
// slope) grew with the area.
TEST(IntervalTightness, ConvTriangleBoundsDoNotGrowWithTheTriangle) {
    const double s = 2.5;
    const double half_diagonal = 0.5 * std::sqrt(0.12);
    const double d = 0.3 - half_diagonal;
    const double cube = s * s * s;
    const double plane_integral = cube * std::numbers::pi / (s * s * (1.0 + s * s * d * d));
    for (const double leg : {2.0, 20.0, 200.0}) {
        SCOPED_TRACE("legs " + std::to_string(leg));
        const CompileResult result = compile_text(triangle_model(leg));
        ASSERT_TRUE(result.ok);
        Evaluator evaluator(result.program, {});
        const glm::dvec3 low(0.4, 0.4, 0.2);
        const glm::dvec3 high(0.6, 0.6, 0.4);
        const Interval bounds = evaluator.interval(low, high);
        const double centre = evaluator.value(0.5 * (low + high));
        EXPECT_LE(bounds.lo, centre);
        EXPECT_GE(bounds.hi, centre);
        // Plus the widening for the point form's rounding, which grows with the area (1.1e-6 at
        // 200).
        EXPECT_LE(bounds.hi, plane_integral + 1e-5);
        // The slope bound at the box's least height is 29.44 (the old one 81 for legs of 2,
        // 8,100 for legs of 200).
        EXPECT_LE(bounds.hi - bounds.lo, 2.0 * 29.45 * half_diagonal + 1e-5);
    }
}

} // namespace
} // namespace hf
