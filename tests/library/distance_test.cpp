// LIBRARY.md section 6: distance primitives, the SARDEF operations and hfSawtooth. Expected values
// are worked out by hand (closed forms of the SARDEF blends at chosen points: circles through the
// point), or, for hfDEllipsoid, found by an independent search over the surface.

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/runtime.hpp"
#include "library_case.hpp"

namespace hf::testing {
namespace {

using glm::dvec3;

const std::vector<double> k_origin = {0, 0, 0};
const double k_sqrt2 = std::numbers::sqrt2;
const double k_pi = std::numbers::pi;
/// The SARDEF angles used below: tan = 0.5, and 22.5 degrees, where the reference's quadratic
/// loses its leading coefficient (it computes 0/0 there).
const double k_alpha_half = std::atan(0.5);
const double k_alpha_eighth = k_pi / 8.0;
/// hfDEllipsoid's Newton iteration stops once its residual is below 1e-6 (as the reference's),
/// which leaves an error of that order in the distance.
constexpr double k_ellipsoid_tolerance = 1e-6;

/// Distance from q to the ellipsoid with half-axes `axes` about the origin, by a grid search over
/// the surface's (theta, phi) parametrisation refined around the best point.
double ellipsoid_search(dvec3 q, dvec3 axes) {
    const auto distance = [&](double theta, double phi) {
        const dvec3 on(axes.x * std::sin(theta) * std::cos(phi),
                       axes.y * std::sin(theta) * std::sin(phi), axes.z * std::cos(theta));
        return glm::length(q - on);
    };
    constexpr int k_grid = 400;
    double best = std::numeric_limits<double>::infinity();
    double best_theta = 0.0;
    double best_phi = 0.0;
    for (int i = 0; i <= k_grid; ++i) {
        for (int j = 0; j < 2 * k_grid; ++j) {
            const double theta = k_pi * i / k_grid;
            const double phi = k_pi * j / k_grid;
            if (distance(theta, phi) < best) {
                best = distance(theta, phi);
                best_theta = theta;
                best_phi = phi;
            }
        }
    }
    double step = k_pi / k_grid;
    for (int round = 0; round < 10; ++round) {
        const double centre_theta = best_theta;
        const double centre_phi = best_phi;
        for (int i = -20; i <= 20; ++i) {
            for (int j = -20; j <= 20; ++j) {
                const double theta = centre_theta + step * i / 10.0;
                const double phi = centre_phi + step * j / 10.0;
                if (distance(theta, phi) < best) {
                    best = distance(theta, phi);
                    best_theta = theta;
                    best_phi = phi;
                }
            }
        }
        step /= 10.0;
    }
    return best;
}

/// hfDInt on the diagonal x = y = v inside the parabolas: the circle about (c, c), c = 2 sqrt(r) m,
/// of radius c - m^2 through (v, v) gives m^2 + 2 (sqrt 2 - 1) sqrt(r) m - sqrt(2) v = 0.
double corner_on_diagonal(double v, double r) {
    const double k = (k_sqrt2 - 1.0) * std::sqrt(r);
    const double m = -k + std::sqrt(k * k + k_sqrt2 * v);
    return m * m;
}

const LibraryCase k_cases[] = {
    // Cones: tan(tau) = R; -(radial cos tau - |axial| sin tau).
    value_case("hfdconex", {array({1, 1, 0}), array(k_origin), real(1)}, 0.0),
    value_case("hfdconex", {array({0, 1, 0}), array(k_origin), real(1)}, -k_sqrt2 / 2),
    value_case("hfdconex", {array({-2, 0, 0}), array(k_origin), real(1)}, k_sqrt2),
    value_case("hfdconex", {array({1.5, 2.2, -0.3}), array({0.5, 0.2, -0.3}), real(2)}, 0.0),
    value_case("hfdconey", {array({3, 1, 4}), array(k_origin), real(1)}, -2 * k_sqrt2),
    value_case("hfdconey", {array({0, 2, 0}), array(k_origin), real(1)}, k_sqrt2),
    value_case("hfdconez", {array({3, 4, -1}), array(k_origin), real(1)}, -2 * k_sqrt2),
    value_case("hfdconez", {array({1, 1, 3}), array({1, 1, 1}), real(1)}, k_sqrt2),
    // Cylinders: R - distance to the line through the centre along u.
    value_case("hfdcylinder", {array({3, 4, 7}), array(k_origin), array({0, 0, 2}), real(1)}, -4.0),
    value_case("hfdcylinder", {array({2, 1, 1}), array({1, 1, 1}), array({1, 1, 0}), real(2)},
               2.0 - 1.0 / k_sqrt2),
    error_case("hfdcylinder", {array({2, 1, 1}), array({1, 1, 1}), array({0, 0, 0}), real(2)},
               "hfDCylinder: axis of zero length"),
    // Ellipsoids: on the axes by hand, elsewhere against the search; positive inside.
    value_case("hfdellipsoid", {array({3, 0, 0}), array(k_origin), real(2), real(2), real(2)}, -1.0,
               k_ellipsoid_tolerance),
    value_case("hfdellipsoid", {array({1.5, 1, 1}), array({1, 1, 1}), real(2), real(2), real(2)},
               1.5, k_ellipsoid_tolerance),
    value_case("hfdellipsoid", {array({5, 0, 0}), array(k_origin), real(3), real(2), real(1)}, -2.0,
               k_ellipsoid_tolerance),
    value_case("hfdellipsoid", {array({0, 0, 0.25}), array(k_origin), real(3), real(2), real(1)},
               0.75, k_ellipsoid_tolerance),
    value_case("hfdellipsoid", {array({2.5, 1.5, 0.8}), array(k_origin), real(3), real(2), real(1)},
               -ellipsoid_search({2.5, 1.5, 0.8}, {3, 2, 1}), k_ellipsoid_tolerance),
    value_case("hfdellipsoid",
               {array({1.5, 1.0, 1.3}), array({0.5, 0.5, 0.5}), real(3), real(2), real(1)},
               ellipsoid_search({1.0, 0.5, 0.8}, {3, 2, 1}), k_ellipsoid_tolerance),
    value_case("hfdellipsoid",
               {array({-0.2, 4.0, 0.1}), array(k_origin), real(1.5), real(2.5), real(0.5)},
               -ellipsoid_search({-0.2, 4.0, 0.1}, {1.5, 2.5, 0.5}), k_ellipsoid_tolerance),
    value_case("hfdellipsoid", {array({1, 1, 1}), array(k_origin), real(0), real(1), real(1)},
               k_sentinel),
    value_case("hfdellipsoid", {array({1, 1, 1}), array(k_origin), real(1), real(1), real(1e-7)},
               k_sentinel),
    // Tori: ring radius 2, tube radius 0.5.
    value_case("hfdtorusx", {array({0, 2, 0}), array(k_origin), real(2), real(0.5)}, 0.5),
    value_case("hfdtorusx", {array({1, 2, 0}), array(k_origin), real(2), real(0.5)}, -0.5),
    value_case("hfdtorusx", {array({1, 1, 1}), array({1, 1, 1}), real(2), real(0.5)}, -1.5),
    value_case("hfdtorusy", {array({2, 0, 0}), array(k_origin), real(2), real(0.5)}, 0.5),
    value_case("hfdtorusy", {array({0, 1, 2}), array(k_origin), real(2), real(0.5)}, -0.5),
    value_case("hfdtorusz", {array({0, 3, 5}), array({0, 0, 5}), real(2), real(0.5)}, -0.5),
    value_case("hfdtorusz", {array({0, 0, 1}), array(k_origin), real(2), real(0.5)},
               -(std::sqrt(5.0) - 0.5)),
    // hfDInt, f1 and f2 positive (bounded blend of radius r): the corner arc on the diagonal, the
    // point on the parabola y = x^2/(4r) (the arc touches the line y = d there, d = y), beyond it
    // (min), the fixed-radius circle about (d + r, d + r) inside the stripe |f2 - f1| <= r, min
    // outside it.
    value_case("hfdint", {real(0.5), real(0.5), real(1), real(0)}, corner_on_diagonal(0.5, 1)),
    value_case("hfdint", {real(1.2), real(1.2), real(2), real(0.3)}, corner_on_diagonal(1.2, 2)),
    value_case("hfdint", {real(1), real(0.25), real(1), real(0)}, 0.25),
    value_case("hfdint", {real(1), real(0.2), real(1), real(0)}, 0.2),
    value_case("hfdint", {real(3), real(3), real(1), real(0)}, 2.0 + k_sqrt2 / 2),
    value_case("hfdint", {real(3), real(3.5), real(1), real(0)}, (9.0 + std::sqrt(7.0)) / 4),
    value_case("hfdint", {real(3), real(4.5), real(1), real(0)}, 3.0),
    value_case("hfdint", {real(4.5), real(3), real(1), real(0)}, 3.0),
    // Both negative (unbounded blend of angle alpha): alpha = 0 is the distance to the corner;
    // tan(alpha) = 1/2 at (-1, -1) gives d = -4 + 2 sqrt(2); alpha = 45 degrees is min.
    value_case("hfdint", {real(-3), real(-4), real(1), real(0)}, -5.0),
    value_case("hfdint", {real(-1), real(-1), real(1), real(k_alpha_half)}, -4.0 + 2 * k_sqrt2),
    value_case("hfdint", {real(-3), real(-4), real(1), real(k_pi / 4)}, -4.0),
    // Mixed signs and zeros: min, with the reference's 0 where one of them is 0.
    value_case("hfdint", {real(-1), real(2), real(1), real(0)}, -1.0),
    value_case("hfdint", {real(2), real(-1), real(1), real(0)}, -1.0),
    value_case("hfdint", {real(0), real(2), real(1), real(0)}, 0.0),
    value_case("hfdint", {real(0), real(-2), real(1), real(0)}, -2.0),
    value_case("hfdint", {real(-2), real(0), real(1), real(0)}, -2.0),
    value_case("hfdint", {real(0), real(0), real(1), real(0)}, 0.0),
    // r < 0 leaves only the stripe's outside tests; the first that holds wins.
    value_case("hfdint", {real(1), real(1.5), real(-1), real(0)}, 1.5),
    // hfDUni mirrors hfDInt: bounded blend where both are negative, angle where both are
    // positive, max elsewhere.
    value_case("hfduni", {real(-0.5), real(-0.5), real(1), real(0)}, -corner_on_diagonal(0.5, 1)),
    value_case("hfduni", {real(-1), real(-0.25), real(1), real(0)}, -0.25),
    value_case("hfduni", {real(-3), real(-3), real(1), real(0)}, -(2.0 + k_sqrt2 / 2)),
    value_case("hfduni", {real(-3), real(-4.5), real(1), real(0)}, -3.0),
    value_case("hfduni", {real(3), real(4), real(1), real(0)}, 5.0),
    value_case("hfduni", {real(1), real(1), real(1), real(k_alpha_half)}, 4.0 - 2 * k_sqrt2),
    // At 22.5 degrees the quadratic is linear: d = (x^2 + y^2) / (2 tan(alpha) (x + y)).
    value_case("hfduni", {real(1), real(1), real(1), real(k_alpha_eighth)}, (k_sqrt2 + 1) / 2),
    value_case("hfduni", {real(-1), real(2), real(1), real(0)}, 2.0),
    value_case("hfduni", {real(0), real(-1), real(1), real(0)}, 0.0),
    value_case("hfduni", {real(0), real(2), real(1), real(0)}, 2.0),
    value_case("hfduni", {real(-1), real(-1.5), real(-1), real(0)}, -1.0),
    // hfDSub is hfDInt with -f2.
    value_case("hfdsub", {real(0.5), real(-0.5), real(1), real(0)}, corner_on_diagonal(0.5, 1)),
    value_case("hfdsub", {real(-1), real(-2), real(1), real(0)}, -1.0),
    value_case("hfdsub", {real(-3), real(4), real(1), real(0)}, -5.0),
    // The stripe blends: circles of radius r about (d +- r, d +- r) through the point; outside
    // the stripe max / min, and for r < 0 (both outside tests hold) the second test wins.
    value_case("hfdblendint", {real(3), real(3), real(1)}, 2.0 + k_sqrt2 / 2),
    value_case("hfdblendint", {real(0), real(5), real(1)}, 0.0),
    value_case("hfdblendint", {real(0), real(0.5), real(-1)}, 0.0),
    value_case("hfdblenduni", {real(-3), real(-3), real(1)}, -(2.0 + k_sqrt2 / 2)),
    value_case("hfdblenduni", {real(0.5), real(0.2), real(1)}, (5.4 - std::sqrt(7.64)) / 4),
    value_case("hfdblenduni", {real(0), real(5), real(1)}, 5.0),
    value_case("hfdblenduni", {real(0), real(0.5), real(-1)}, 0.5),
    // hfSawtooth(t, n, a, f) with f t = 1/8: sin(pi/4) and sin(pi/2)/2 are the first two terms.
    value_case("hfsawtooth", {real(0.125), real(3), real(1), real(1)},
               (2 / k_pi) * (0.5 - k_sqrt2 / 2 - 0.5)),
    value_case("hfsawtooth", {real(0.25), real(3), real(2), real(0.5)},
               (1 / k_pi) * (0.5 - k_sqrt2 / 2 - 0.5)),
    value_case("hfsawtooth", {real(0.125), real(2.9), real(1), real(1)},
               (2 / k_pi) * (0.5 - k_sqrt2 / 2)),
    value_case("hfsawtooth", {real(0.125), real(1.9), real(1), real(1)}, 0.0),
    value_case("hfsawtooth", {real(0.125), real(-5), real(0), real(1)}, 0.0),
    error_case("hfsawtooth", {real(0.125), real(3), real(0), real(1)}, "hfSawtooth: a is zero"),
    error_case("hfsawtooth", {real(0.125), real(70000), real(1), real(1)},
               "hfSawtooth: more than 65000 terms"),
};

class DistanceTest : public ::testing::TestWithParam<LibraryCase> {};

TEST_P(DistanceTest, Value) { check_case(GetParam()); }

/// The interval form contains the point values around the same arguments (docs/interval.md).
TEST_P(DistanceTest, IntervalFormContainsPointValues) { check_interval_forms(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Table, DistanceTest, ::testing::ValuesIn(k_cases), case_name);

double call_real(const char* function, std::initializer_list<double> values) {
    const Builtin* row = find_builtin(function);
    std::vector<ArgValue> args;
    for (const double v : values) {
        args.push_back({v, nullptr, 0});
    }
    EvalStatus status;
    const double value = row->cpu(args, status);
    EXPECT_FALSE(status.failed());
    return value;
}

/// Off the diagonal the bounded blend of hfDInt puts (x, y) on the arc, facing the origin, of the
/// circle about (c, c), c = 2 sqrt(r d), of radius c - d: checked at points between the
/// parabolas y = x^2/(4r) and x = y^2/(4r).
TEST(Sardef, CornerBlendLiesOnItsCircle) {
    const double points[][3] = {{0.6, 0.9, 1.0}, {0.3, 0.2, 0.5}, {1.9, 1.1, 2.0}, {2.5, 3.5, 4.0}};
    for (const auto& [x, y, r] : points) {
        SCOPED_TRACE(std::to_string(x) + ", " + std::to_string(y) + ", r = " + std::to_string(r));
        const double d = call_real("hfdint", {x, y, r, 0.0});
        const double c = 2.0 * std::sqrt(r * d);
        EXPECT_NEAR(std::hypot(x - c, y - c), c - d, 1e-12);
        EXPECT_GE(c, std::max(x, y));
        EXPECT_LT(d, std::min(x, y));
        EXPECT_NEAR(call_real("hfduni", {-x, -y, r, 0.0}), -d, 1e-12);
    }
}

} // namespace
} // namespace hf::testing

namespace hf::testing {
namespace {

/// The model m = hfDEllipsoid(x, origin, a, b, c), compiled without GLSL.
CompileResult ellipsoid_model(double a, double b, double c) {
    CompileOptions options;
    options.emit_glsl = false;
    const std::string text =
        "m(x[3], a[1])\n{\n  array c[3];\n  c = [0, 0, 0];\n  m = hfDEllipsoid(x, c, " +
        std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c) + ");\n}\n";
    return compile(SourceFile{"ellipsoid.hf", text}, options);
}

// The reference's iteration stops at an absolute residual, which a small ellipsoid's starts
// below: its value is then no distance (0.132 where the distance is 0.107), so no Lipschitz bound
// holds and its boxes are unknown; with every half-axis at least 1 the value is the distance and
// boxes are bounded.
// Below a half-axis of 1 the value is no distance (the Lipschitz bound would be wrong), and the
// interval is bounded by where the box is instead (docs/interval.md): here a box outside.
TEST(DistanceEllipsoid, SmallAxesGetTheReachBoundLargeOnesTheLipschitzBound) {
    const CompileResult small = ellipsoid_model(0.25, 0.32, 0.25);
    ASSERT_TRUE(small.ok);
    Evaluator small_eval(small.program, {});
    const double small_value = small_eval.value(dvec3(0.3, 0.2, 0.1));
    const double small_distance = ellipsoid_search(dvec3(0.3, 0.2, 0.1), dvec3(0.25, 0.32, 0.25));
    EXPECT_GT(std::abs(-small_value - small_distance), 0.05 * small_distance)
        << "the small ellipsoid's value became a distance: its interval could be bounded again";
    const Interval small_box = small_eval.interval(dvec3(0.3, 0.2, 0.1), dvec3(0.35, 0.25, 0.15));
    EXPECT_LE(small_box.lo, small_value);
    EXPECT_GE(small_box.hi, small_value);
    // -(min |d| - max axis): the box's nearest corner is 0.374 from the centre.
    EXPECT_LT(small_box.hi, -0.05);

    const CompileResult large = ellipsoid_model(2.5, 3.2, 2.5);
    ASSERT_TRUE(large.ok);
    Evaluator large_eval(large.program, {});
    const double large_value = large_eval.value(dvec3(3.0, 2.0, 1.0));
    EXPECT_NEAR(-large_value, ellipsoid_search(dvec3(3.0, 2.0, 1.0), dvec3(2.5, 3.2, 2.5)), 1e-4);
    const Interval large_box = large_eval.interval(dvec3(3.0, 2.0, 1.0), dvec3(3.5, 2.5, 1.5));
    EXPECT_LT(large_box.hi, 0.0);
}

} // namespace
} // namespace hf::testing
