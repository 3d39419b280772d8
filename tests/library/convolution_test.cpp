// LIBRARY.md section 3: convolution surfaces. Expected values come from slow, independent
// quadratures of the Cauchy kernel 1/(1 + S^2 r^2)^2 (composite Simpson rules along segments and
// arcs and over triangles, nothing shared with the closed forms under test), or by hand. What the
// quadratures showed about the reference's closed forms: segments integrate over arc length,
// arcs over the angle (not r times it), and triangles give S^3 times the area integral.

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "hf2glsl/runtime.hpp"
#include "library_case.hpp"

namespace hf::testing {
namespace {

using glm::dvec3;

/// Simpson panels of the quadratures; their error is far below the tolerances used here.
constexpr int k_panels = 2000;
constexpr int k_triangle_panels = 400;
/// Absolute tolerance against the quadratures.
constexpr double k_quadrature_tolerance = 1e-9;
/// Degrees to radians with the reference's pi (hfConvArc.c).
constexpr double k_degree = 3.141592 / 180.0;

double kernel(dvec3 x, dvec3 y, double s) {
    const double k = 1.0 + s * s * glm::dot(x - y, x - y);
    return 1.0 / (k * k);
}

/// Composite Simpson rule for g on [0, 1] with k_panels panels.
template <typename G> double simpson(G g, int panels = k_panels) {
    const double h = 1.0 / panels;
    double sum = g(0.0) + g(1.0);
    for (int i = 1; i < panels; ++i) {
        sum += (i % 2 == 1 ? 4.0 : 2.0) * g(i * h);
    }
    return sum * h / 3.0;
}

/// The kernel integrated along b -> e (arc length).
double segment_integral(dvec3 x, dvec3 b, dvec3 e, double s) {
    const double l = glm::length(e - b);
    return l * simpson([&](double u) { return kernel(x, b + u * (e - b), s); });
}

/// S^3 times the kernel integrated over the triangle (area), through the collapsed map
/// a1 + u (a2 - a1) + u v (a3 - a2) of the unit square (Jacobian u |(a2 - a1) x (a3 - a2)|).
double triangle_integral(dvec3 x, dvec3 a1, dvec3 a2, dvec3 a3, double s) {
    const double jacobian = glm::length(glm::cross(a2 - a1, a3 - a2));
    const auto along_v = [&](double u) {
        const auto at = [&](double v) {
            return kernel(x, a1 + u * (a2 - a1) + u * v * (a3 - a2), s);
        };
        return u * simpson(at, k_triangle_panels);
    };
    return s * s * s * jacobian * simpson(along_v, k_triangle_panels);
}

/// The kernel integrated over the angle phi in [0, theta] along r (cos phi, sin phi, 0).
double arc_integral(dvec3 q, double r, double s, double theta) {
    return theta * simpson([&](double u) {
               const double phi = u * theta;
               return kernel(q, r * dvec3(std::cos(phi), std::sin(phi), 0.0), s);
           });
}

std::vector<double> flat(std::initializer_list<dvec3> points) {
    std::vector<double> out;
    for (const dvec3& p : points) {
        out.insert(out.end(), {p.x, p.y, p.z});
    }
    return out;
}

const dvec3 k_p(0.3, 0.4, 0.2);
const dvec3 k_q(1.5, -0.7, 0.9);
const dvec3 k_b1(0, 0, 0), k_e1(1, 1, 0), k_b2(1, 0, 0), k_e2(1, 1, 1.5);
const dvec3 k_t1(0, 0, 0), k_t2(2, 0, 0), k_t3(0.5, 1.2, 0);
const dvec3 k_u1(0, 0, 0.5), k_u2(0, 1, 0.5), k_u3(0.2, 0.2, 1.5);
const dvec3 k_v1(0, 0, 0), k_v2(1, 0, 0), k_v3(0, 1, 0), k_v4(0, 0, 1);

/// hfConvLineR's threshold: the kernel along the segment at distance R from its start,
/// perpendicular to it.
double line_r_threshold(dvec3 b, dvec3 e, double r) {
    const double s = r < 1.0 ? 1.0 / r : 1.0;
    const dvec3 side = glm::normalize(glm::cross(e - b, dvec3(0, 0, 1)));
    return segment_integral(b + r * side, b, e, s);
}

/// hfConvLineR's sum: accumulated while below 1, clamped at 1.
double line_r_sum(std::initializer_list<double> parts) {
    double f = 0.0;
    for (const double part : parts) {
        if (f < 1.0) {
            f = std::min(f + part, 1.0);
        }
    }
    return f;
}

const LibraryCase k_cases[] = {
    // hfConvPoint by hand: r^2 = 0.25 and S = 2 give 1/(1 + 1)^2; at a point itself, 1.
    value_case("hfconvpoint", {array({0.5, 0, 0}), array({0, 0, 0}), array({2}), real(0.1)},
               0.25 - 0.1),
    value_case("hfconvpoint",
               {array({0, 0, 0}), array({0, 0, 0, 1, 0, 0}), array({1, 2}), real(0.5)},
               1.0 + 1.0 / 25.0 - 0.5),
    value_case("hfconvline",
               {array(flat({k_p})), array(flat({k_b1, k_b2})), array(flat({k_e1, k_e2})),
                array({1.3, 0.7}), real(0.5)},
               segment_integral(k_p, k_b1, k_e1, 1.3) + segment_integral(k_p, k_b2, k_e2, 0.7) -
                   0.5,
               k_quadrature_tolerance),
    value_case(
        "hfconvline",
        {array(flat({k_q})), array(flat({k_b2})), array(flat({k_e2})), array({2.5}), real(0)},
        segment_integral(k_q, k_b2, k_e2, 2.5), k_quadrature_tolerance),
    // On the segment's axis, beyond its end.
    value_case("hfconvline",
               {array({3, 0, 0}), array(flat({k_b1})), array({1, 0, 0}), array({1}), real(0)},
               segment_integral(dvec3(3, 0, 0), k_b1, dvec3(1, 0, 0), 1.0), k_quadrature_tolerance),
    error_case("hfconvline",
               {array(flat({k_p})), array(flat({k_b1, k_b2})), array(flat({k_e1, k_b2})),
                array({1, 1}), real(0.5)},
               "hfConvLine: segment of zero length"),
    error_case(
        "hfconvline",
        {array(flat({k_p})), array(flat({k_b1})), array(flat({k_e1})), array({0}), real(0.5)},
        "hfConvLine: S is zero"),
    value_case("hfconvcurve",
               {array(flat({k_p})), array(flat({k_b1, k_e1, k_e2})), array({1.1, 0.9}), real(0.4)},
               segment_integral(k_p, k_b1, k_e1, 1.1) + segment_integral(k_p, k_e1, k_e2, 0.9) -
                   0.4,
               k_quadrature_tolerance),
    error_case("hfconvcurve",
               {array(flat({k_p})), array(flat({k_b1, k_e1, k_e1})), array({1, 1}), real(0.5)},
               "hfConvCurve: segment of zero length"),
    error_case("hfconvcurve",
               {array(flat({k_p})), array(flat({k_b1, k_e1})), array({0}), real(0.5)},
               "hfConvCurve: S is zero"),
    // R < 1: S = 1/R; the two segments' sum stays below 1.
    value_case(
        "hfconvliner",
        {array(flat({k_q})), array(flat({k_b1, k_b2})), array(flat({k_e1, k_e2})), real(0.4)},
        line_r_sum(
            {segment_integral(k_q, k_b1, k_e1, 2.5), segment_integral(k_q, k_b2, k_e2, 2.5)}) -
            line_r_threshold(k_b2, k_e2, 0.4),
        k_quadrature_tolerance),
    // R >= 1: S = 1; near both segments the sum is clamped at 1.
    value_case("hfconvliner",
               {array({1, 0.5, 0}), array(flat({k_b1, k_b2})), array(flat({k_e1, k_e2})), real(2)},
               line_r_sum({segment_integral(dvec3(1, 0.5, 0), k_b1, k_e1, 1.0),
                           segment_integral(dvec3(1, 0.5, 0), k_b2, k_e2, 1.0)}) -
                   line_r_threshold(k_b2, k_e2, 2.0),
               k_quadrature_tolerance),
    error_case("hfconvliner",
               {array(flat({k_p})), array(flat({k_b1})), array(flat({k_e1})), real(0)},
               "hfConvLineR: R is zero"),
    error_case("hfconvliner",
               {array(flat({k_p})), array(flat({k_e1})), array(flat({k_e1})), real(0.5)},
               "hfConvLineR: segment of zero length"),
    value_case("hfconvtriangle",
               {array(flat({k_p})), array(flat({k_t1, k_t2, k_t3, k_u1, k_u2, k_u3})),
                array({1.5, 0.8}), real(0.2)},
               triangle_integral(k_p, k_t1, k_t2, k_t3, 1.5) +
                   triangle_integral(k_p, k_u1, k_u2, k_u3, 0.8) - 0.2,
               k_quadrature_tolerance),
    // The same triangle with its longest edge in each of the three places.
    value_case("hfconvtriangle",
               {array(flat({k_q})), array(flat({k_t1, k_t2, k_t3})), array({1.2}), real(0)},
               triangle_integral(k_q, k_t1, k_t2, k_t3, 1.2), k_quadrature_tolerance),
    value_case("hfconvtriangle",
               {array(flat({k_q})), array(flat({k_t3, k_t1, k_t2})), array({1.2}), real(0)},
               triangle_integral(k_q, k_t1, k_t2, k_t3, 1.2), k_quadrature_tolerance),
    value_case("hfconvtriangle",
               {array(flat({k_q})), array(flat({k_t2, k_t3, k_t1})), array({1.2}), real(0)},
               triangle_integral(k_q, k_t1, k_t2, k_t3, 1.2), k_quadrature_tolerance),
    // A right angle: the foot of the height is a vertex.
    value_case("hfconvtriangle",
               {array(flat({k_p})), array(flat({k_v1, k_v2, k_v3})), array({2}), real(0)},
               triangle_integral(k_p, k_v1, k_v2, k_v3, 2.0), k_quadrature_tolerance),
    error_case("hfconvtriangle",
               {array(flat({k_p})), array(flat({k_v1, k_v2, dvec3(3, 0, 0)})), array({1}), real(0)},
               "hfConvTriangle: triangle without area"),
    error_case("hfconvtriangle",
               {array(flat({k_p})), array(flat({k_v2, k_v2, k_v2})), array({1}), real(0)},
               "hfConvTriangle: triangle without area"),
    error_case("hfconvtriangle",
               {array(flat({k_p})), array(flat({k_v1, k_v2, k_v3})), array({0}), real(0)},
               "hfConvTriangle: S is zero"),
    // 1-based vertex numbers, truncated: 3.7 is vertex 3.
    value_case("hfconvmesh",
               {array(flat({k_p})), array(flat({k_v1, k_v2, k_v3, k_v4})),
                array({1, 2, 3, 1, 3.7, 4}), array({1.5, 0.8}), real(0.2)},
               triangle_integral(k_p, k_v1, k_v2, k_v3, 1.5) +
                   triangle_integral(k_p, k_v1, k_v3, k_v4, 0.8) - 0.2,
               k_quadrature_tolerance),
    // Only whole triples of vect are vertices (10 elements: 3 vertices).
    value_case("hfconvmesh",
               {array(flat({k_q})), array({0, 0, 0, 1, 0, 0, 0, 1, 0, 7}), array({3, 2, 1}),
                array({1}), real(0)},
               triangle_integral(k_q, k_v1, k_v2, k_v3, 1.0), k_quadrature_tolerance),
    error_case("hfconvmesh",
               {array(flat({k_p})), array({0, 0, 0, 1, 0, 0, 0, 1, 0, 7}), array({1, 2, 4}),
                array({1}), real(0)},
               "hfConvMesh: vertex index out of range"),
    error_case("hfconvmesh",
               {array(flat({k_p})), array(flat({k_v1, k_v2, k_v3})), array({0.5, 2, 3}), array({1}),
                real(0)},
               "hfConvMesh: vertex index out of range"),
    error_case("hfconvmesh",
               {array(flat({k_p})), array(flat({k_v1, k_v2, k_v3})), array({1, 2, 2}), array({1}),
                real(0)},
               "hfConvMesh: triangle without area"),
    error_case("hfconvmesh",
               {array(flat({k_p})), array(flat({k_v1, k_v2, k_v3})), array({1, 2, 3}), array({0}),
                real(0)},
               "hfConvMesh: S is zero"),
    // angle = -EPS becomes exactly 0 in the call, so the local frame is the world frame: the
    // arc starts on +x and sweeps toward +y.
    value_case("hfconvarc",
               {array(flat({k_p})), array({0, 0, 0}), array({1}), array({90}), array({0, 0, 1}),
                array({-k_eps}), array({1.5}), real(0.3)},
               arc_integral(k_p, 1.0, 1.5, 90 * k_degree) - 0.3, k_quadrature_tolerance),
    value_case("hfconvarc",
               {array({0.1, 0.9, 0.1}), array({0, 0, 0}), array({1}), array({90}), array({0, 0, 1}),
                array({-k_eps}), array({1.5}), real(0)},
               arc_integral(dvec3(0.1, 0.9, 0.1), 1.0, 1.5, 90 * k_degree), k_quadrature_tolerance),
    // Over 180 degrees the excess is a second arc that continues the first; over 360 clamped.
    value_case("hfconvarc",
               {array(flat({k_q})), array({0.5, 0, 0}), array({0.6}), array({270}),
                array({0, 0, 1}), array({-k_eps}), array({2}), real(0)},
               arc_integral(k_q - dvec3(0.5, 0, 0), 0.6, 2.0, 270 * k_degree),
               k_quadrature_tolerance),
    value_case("hfconvarc",
               {array(flat({k_p})), array({0, 0, 0}), array({1.2}), array({400}), array({0, 0, 1}),
                array({-k_eps}), array({0.8}), real(0)},
               arc_integral(k_p, 1.2, 0.8, 360 * k_degree), k_quadrature_tolerance),
    // Turned by 90 degrees about x, the local frame is (x, z, -y) of the world: the arc sweeps
    // from +x toward +z. The EPS nudges of axis and angle move the value by about 1e-6.
    value_case("hfconvarc",
               {array(flat({k_p})), array({0, 0, 0}), array({1}), array({120}), array({1, 0, 0}),
                array({90}), array({1.5}), real(0)},
               arc_integral(dvec3(k_p.x, k_p.z, -k_p.y), 1.0, 1.5, 120 * k_degree), 1e-5),
};

class ConvolutionTest : public ::testing::TestWithParam<LibraryCase> {};

TEST_P(ConvolutionTest, Value) { check_case(GetParam()); }

/// The interval form contains the point values around the same arguments (docs/interval.md).
TEST_P(ConvolutionTest, IntervalFormContainsPointValues) { check_interval_forms(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Table, ConvolutionTest, ::testing::ValuesIn(k_cases), case_name);

/// Calls hfConvArc with two arcs through the table; theta and angle are written back.
double conv_arc(std::vector<double>& theta, std::vector<double>& angle) {
    const Builtin* row = find_builtin("hfconvarc");
    std::vector<double> x = flat({k_p});
    std::vector<double> center = {0, 0, 0, 0, 0, 0};
    std::vector<double> radius = {1, 1};
    std::vector<double> axis = {0, 0, 1, 0, 0, 1};
    std::vector<double> s = {1.5, 1.5};
    const auto array_arg = [](std::vector<double>& v) {
        return ArgValue{0.0, v.data(), static_cast<int>(v.size())};
    };
    const std::vector<ArgValue> args = {
        array_arg(x),    array_arg(center), array_arg(radius), array_arg(theta),
        array_arg(axis), array_arg(angle),  array_arg(s),      ArgValue{0.0, nullptr, 0}};
    EvalStatus status;
    const double value = row->cpu(args, status);
    EXPECT_FALSE(status.failed());
    return value;
}

TEST(ConvArc, WritesThetaAndAngleBack) {
    std::vector<double> theta = {90, 270};
    std::vector<double> angle = {-k_eps, -k_eps};
    const double first = conv_arc(theta, angle);
    EXPECT_NEAR(
        first, arc_integral(k_p, 1, 1.5, 90 * k_degree) + arc_integral(k_p, 1, 1.5, 270 * k_degree),
        k_quadrature_tolerance);
    EXPECT_EQ(theta, (std::vector<double>{90, 180}));
    EXPECT_EQ(angle, (std::vector<double>{0, 0}));
    // The second call sees theta = 180 and angle = EPS: only half a circle is left.
    const double second = conv_arc(theta, angle);
    EXPECT_NEAR(
        second,
        arc_integral(k_p, 1, 1.5, 90 * k_degree) + arc_integral(k_p, 1, 1.5, 180 * k_degree), 1e-6);
    EXPECT_EQ(angle, (std::vector<double>{k_eps, k_eps}));
}

TEST(ConvArc, MarksThetaAndAngleMutated) {
    const Builtin* row = find_builtin("hfconvarc");
    ASSERT_NE(row, nullptr);
    for (std::size_t k = 0; k < row->params.size(); ++k) {
        EXPECT_EQ(row->params[k].mutated, k == 3 || k == 5) << "parameter " << k + 1;
    }
}

/// The length rules of LIBRARY.md: per primitive, and which array defines N.
TEST(Convolution, ArrayLengthRules) {
    struct Rule {
        const char* function;
        std::size_t param;
        int per_n;
        int extra;
        bool defines_n;
        bool any;
    };
    const Rule rules[] = {
        {"hfconvpoint", 0, 0, 3, false, false},    {"hfconvpoint", 1, 3, 0, false, false},
        {"hfconvpoint", 2, 1, 0, true, false},     {"hfconvline", 1, 3, 0, false, false},
        {"hfconvline", 2, 3, 0, false, false},     {"hfconvline", 3, 1, 0, true, false},
        {"hfconvcurve", 1, 3, 3, false, false},    {"hfconvcurve", 2, 1, 0, true, false},
        {"hfconvliner", 1, 3, 0, false, false},    {"hfconvliner", 2, 3, 0, true, false},
        {"hfconvtriangle", 1, 9, 0, false, false}, {"hfconvtriangle", 2, 1, 0, true, false},
        {"hfconvmesh", 1, 0, 0, false, true},      {"hfconvmesh", 2, 3, 0, false, false},
        {"hfconvmesh", 3, 1, 0, true, false},      {"hfconvarc", 1, 3, 0, false, false},
        {"hfconvarc", 2, 1, 0, false, false},      {"hfconvarc", 4, 3, 0, false, false},
        {"hfconvarc", 6, 1, 0, true, false},
    };
    for (const Rule& rule : rules) {
        SCOPED_TRACE(std::string(rule.function) + " parameter " + std::to_string(rule.param + 1));
        const Builtin* row = find_builtin(rule.function);
        ASSERT_NE(row, nullptr);
        const ParamSpec& param = row->params[rule.param];
        EXPECT_EQ(param.kind, ArgKind::Array);
        EXPECT_EQ(param.length.per_n, rule.per_n);
        EXPECT_EQ(param.length.extra, rule.extra);
        EXPECT_EQ(param.length.defines_n, rule.defines_n);
        EXPECT_EQ(param.length.any, rule.any);
        EXPECT_FALSE(param.length.at_least);
    }
}

} // namespace
} // namespace hf::testing
