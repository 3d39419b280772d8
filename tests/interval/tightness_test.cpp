// How tight interval forms are where it decides the marching's cost (docs/interval.md). Each
// bound here fails on the looser form it replaced.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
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

// 30 boxes 0.05 on a side over models/bezier.hf's box: the interval's width against the range
// of the values at 27 points of the box (its corners, edge and face centres, centre). The
// Bernstein sums over intervals alone were 5.56 times that range for the median box and 12.1
// for the 90th percentile (the weights of both signs do not cancel over intervals); met with
// the mean-value form, 1.73 and 2.27. (The worst box, where the values barely vary, is printed,
// not bounded: 870 before, 29 after.)
TEST(IntervalTightness, BezierVolumeIsNearTheRangeOverSmallBoxes) {
    std::string error;
    const std::optional<SourceFile> source =
        read_source_file(std::string(HFSKETCH_MODELS_DIR) + "/bezier.hf", error);
    ASSERT_TRUE(source) << error;
    const CompileResult result = compile(*source, CompileOptions{});
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
    std::vector<double> ratios;
    for (int n = 0; n < 30; ++n) {
        // One draw a statement: the order of a call's arguments is the compiler's.
        glm::dvec3 centre;
        centre.x = coordinate(random);
        centre.y = coordinate(random);
        centre.z = coordinate(random);
        const glm::dvec3 low = centre - 0.025;
        const glm::dvec3 high = centre + 0.025;
        const Interval bounds = evaluator.interval(low, high);
        double lo = INFINITY;
        double hi = -INFINITY;
        for (int k = 0; k < 27; ++k) {
            const glm::dvec3 at(k % 3, k / 3 % 3, k / 9);
            const double value = evaluator.value(low + 0.5 * at * (high - low));
            lo = std::min(lo, value);
            hi = std::max(hi, value);
        }
        ASSERT_LE(bounds.lo, lo);
        ASSERT_GE(bounds.hi, hi);
        ratios.push_back((bounds.hi - bounds.lo) / std::max(hi - lo, 1e-9));
    }
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios[ratios.size() / 2];
    const double ninetieth = ratios[ratios.size() * 9 / 10];
    std::printf("interval width / range of values: median %.2f, 90th percentile %.2f, worst %.2f\n",
                median, ninetieth, ratios.back());
    EXPECT_LE(median, 2.5);
    EXPECT_LE(ninetieth, 4.0);
}

// hfDEllipsoid with half-axes below 1: its interval used to be unknown (the reference's iteration
// stops far from the closest point there), so every ray near one was marched point by point.
// Now boxes are bounded by where they are: a box 0.1 or more outside the ellipsoid's bounding
// sphere has an upper bound below 0, and every box holds the values at its grid points.
TEST(IntervalTightness, SmallDistanceEllipsoidsBoundBoxesAwayFromThem) {
    const CompileResult result =
        compile_text("m(x[3], a[1])\n{\n  array c[3];\n  c = [0.1, -0.2, 0.05];\n"
                     "  m = hfDEllipsoid(x, c, 0.25, 0.32, 0.12);\n}\n");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    const glm::dvec3 centre(0.1, -0.2, 0.05);
    std::mt19937 random(11);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    std::uniform_real_distribution<double> size(0.001, 0.3);
    int far_boxes = 0;
    for (int box = 0; box < 400; ++box) {
        glm::dvec3 low;
        low.x = centre.x + coordinate(random);
        low.y = centre.y + coordinate(random);
        low.z = centre.z + coordinate(random);
        const glm::dvec3 high = low + glm::dvec3(size(random));
        const Interval bounds = evaluator.interval(low, high);
        for (int k = 0; k < 27; ++k) {
            const glm::dvec3 t(k % 3 * 0.5, k / 3 % 3 * 0.5, k / 9 * 0.5);
            const glm::dvec3 p = low + t * (high - low);
            const double value = evaluator.value(p);
            EXPECT_LE(bounds.lo, value);
            EXPECT_GE(bounds.hi, value);
        }
        const glm::dvec3 nearest = glm::clamp(centre, low, high);
        if (glm::length(nearest - centre) >= 0.32 + 0.1) {
            ++far_boxes;
            EXPECT_LT(bounds.hi, 0.0);
        }
    }
    EXPECT_GT(far_boxes, 100);
}

} // namespace
} // namespace hf
