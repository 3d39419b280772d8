// LIBRARY.md section 2: primitives. Expected values are worked out by hand from the formulas.

#include <cmath>

#include "hf2glsl/runtime.hpp"
#include "library_case.hpp"

namespace hf::testing {
namespace {

const std::vector<double> k_origin = {0, 0, 0};
const std::vector<double> k_unit_box = {0, 0, 0, 1, 1, 1};

/// The R-function intersection a + b - sqrt(a^2 + b^2), restated for the expected values.
double r_int(double a, double b) { return a + b - std::sqrt(a * a + b * b); }

/// Expected hfBezierVolume value: the clip box of the unit cube at (cx, cy, cz) factors, then B.
double bezier_expected(double cx, double cy, double cz, double b) {
    return r_int(r_int(r_int(cx, cy), cz), b);
}

const LibraryCase k_cases[] = {
    value_case("hfsphere", {array({1, 2, 3}), array(k_origin), real(4)}, 16.0 - 14.0),
    value_case("hfsphere", {array({1, 2, 3}), array({1, 2, 2}), real(0.5)}, 0.25 - 1.0),
    value_case("hfellipsoid", {array({1, 1, 1}), array(k_origin), real(2), real(1), real(4)},
               1.0 - 0.25 - 1.0 - 0.0625),
    value_case("hfellipsoid", {array({1, 1, 1}), array(k_origin), real(0), real(1), real(4)},
               k_sentinel),
    value_case("hfcylinderx", {array({5, 1, 2}), array({0, 0, 1}), real(2)}, 4.0 - 1.0 - 1.0),
    value_case("hfcylindery", {array({1, 5, 2}), array(k_origin), real(3)}, 9.0 - 1.0 - 4.0),
    value_case("hfcylinderz", {array({1, 2, 5}), array({1, 0, 0}), real(3)}, 9.0 - 0.0 - 4.0),
    value_case("hfellcylx", {array({9, 1, 2}), array(k_origin), real(2), real(4)},
               1.0 - 0.25 - 0.25),
    value_case("hfellcyly", {array({2, 9, 1}), array(k_origin), real(2), real(4)},
               1.0 - 1.0 - 0.0625),
    value_case("hfellcylz", {array({1, 2, 9}), array(k_origin), real(2), real(4)},
               1.0 - 0.25 - 0.25),
    value_case("hfellcylz", {array({1, 2, 9}), array(k_origin), real(2), real(1e-7)}, k_sentinel),
    value_case("hfconex", {array({3, 1, 2}), array(k_origin), real(2)}, 9.0 - 0.25 - 1.0),
    value_case("hfconey", {array({1, 3, 2}), array(k_origin), real(2)}, 9.0 - 0.25 - 1.0),
    value_case("hfconez", {array({1, 2, 3}), array(k_origin), real(2)}, 9.0 - 0.25 - 1.0),
    error_case("hfconex", {array({3, 1, 2}), array(k_origin), real(0)}, "division by zero"),
    value_case("hfellconex", {array({3, 1, 2}), array(k_origin), real(1), real(2)},
               9.0 - 1.0 - 1.0),
    value_case("hfellconey", {array({1, 3, 2}), array(k_origin), real(1), real(2)},
               9.0 - 1.0 - 1.0),
    value_case("hfellconez", {array({1, 2, 3}), array(k_origin), real(1), real(2)},
               9.0 - 1.0 - 1.0),
    // On the ring's circle at axial distance 1: r0^2 - 1.
    value_case("hftorusx", {array({1, 3, 4}), array(k_origin), real(5), real(2)}, 3.0),
    value_case("hftorusy", {array({3, 1, 4}), array(k_origin), real(5), real(2)}, 3.0),
    value_case("hftorusz", {array({3, 4, 1}), array(k_origin), real(5), real(2)}, 3.0),
    value_case("hftorusz", {array(k_origin), array(k_origin), real(5), real(2)}, 4.0 - 25.0),
    value_case("hfblock", {array({1, 1, 1}), array(k_origin), real(2), real(2), real(2)},
               r_int(r_int(1, 1), 1)),
    value_case("hfblock", {array({3, 1, 1}), array({1, 0, 0}), real(1), real(2), real(2)},
               r_int(r_int(2 * -1, 1), 1)),
    value_case("hfblock", {array({1, 1, 1}), array(k_origin), real(2), real(-1), real(2)},
               k_sentinel),
    value_case("hfsuperell",
               {array({0.5, 0, 0}), array(k_origin), real(1), real(1), real(1), real(1), real(1)},
               0.75),
    value_case(
        "hfsuperell",
        {array({0.5, 0.5, 0.5}), array(k_origin), real(1), real(1), real(1), real(2), real(1)},
        1.0 - std::sqrt(0.5) - 0.5),
    value_case(
        "hfsuperell",
        {array({0.5, 0.5, 0.5}), array(k_origin), real(1), real(1), real(1), real(0), real(1)},
        k_sentinel),
    value_case("hfblobby",
               {array(k_origin), array({0, 1}), array({0, 0}), array({0, 0}), array({1, 2}),
                array({1, 3}), real(0.5)},
               1.0 + 3.0 * std::exp(-2.0) - 0.5),
    // d = 0 is skipped; r = 0.5 <= d/3; d/3 < r = 2 < d.
    value_case("hfmetaball",
               {array(k_origin), array({0.5, 2, 0}), array({0, 0, 0}), array({0, 0, 0}),
                array({1, 1, 1}), array({3, 3, 0}), real(0.1)},
               (1.0 - 3.0 / 36.0) + 1.5 / 9.0 - 0.1),
    value_case(
        "hfmetaball",
        {array(k_origin), array({4}), array({0}), array({0}), array({1}), array({3}), real(0.1)},
        -0.1),
    // r = 1, d = 2: 1 - 22/36 + 17/144 - 4/576 = 0.5; the second element is out of reach.
    value_case(
        "hfsoft",
        {array(k_origin), array({1, 5}), array({0, 0}), array({0, 0}), array({2, 2}), real(0.2)},
        0.5 - 0.2),
    value_case("hfsoft", {array(k_origin), array({0}), array({0}), array({0}), array({0}), real(0)},
               0.0),
    value_case("hfnoiseg", {array(k_origin), real(2.5), real(0.7), real(1.4)}, 0.0),
    value_case("hfnoiseg", {array({1, 2, 3}), real(1), real(1), real(0.5)},
               (std::sin(1.0) + std::sin(1 / 1.35 + 0.5 * std::sin(3.0)) / 1.17) *
                   (std::sin(2.0) + std::sin(2 / 1.35 + 0.5 * std::sin(1.0)) / 1.17) *
                   (std::sin(3.0) + std::sin(3 / 1.35 + 0.5 * std::sin(2.0)) / 1.17)),
    value_case("hfbeziervolume",
               {array({0.5, 0.5, 0.5}), real(1), real(1), real(1), array(k_unit_box), array({2})},
               bezier_expected(0.25, 0.25, 0.25, 2.0)),
    // One axis of degree 1 at a time: u = 0.25 from x, t = 0.25 from z, v = 0.25 from y.
    value_case(
        "hfbeziervolume",
        {array({0.25, 0.5, 0.5}), real(2), real(1), real(1), array(k_unit_box), array({1, 3})},
        bezier_expected(0.1875, 0.25, 0.25, 1.5)),
    value_case(
        "hfbeziervolume",
        {array({0.5, 0.5, 0.25}), real(1), real(2), real(1), array(k_unit_box), array({1, 3})},
        bezier_expected(0.25, 0.25, 0.1875, 1.5)),
    value_case(
        "hfbeziervolume",
        {array({0.5, 0.25, 0.5}), real(1), real(1), real(2), array(k_unit_box), array({1, 3})},
        bezier_expected(0.25, 0.1875, 0.25, 1.5)),
    value_case(
        "hfbeziervolume",
        {array({0.25, 0.5, 0.5}), real(2.7), real(1), real(1), array(k_unit_box), array({1, 3})},
        bezier_expected(0.1875, 0.25, 0.25, 1.5)),
    // w[i] = i: B = 4 E[i] + 2 E[j] + E[k] with E[i] = u = 0.25, E[j] = t = 0.75, E[k] = v = 0.5.
    value_case("hfbeziervolume",
               {array({0.25, 0.5, 0.75}), real(2), real(2), real(2), array(k_unit_box),
                array({0, 1, 2, 3, 4, 5, 6, 7})},
               bezier_expected(0.1875, 0.25, 0.1875, 3.0)),
    value_case("hfbeziervolume",
               {array({0.5, 0.5, 0.5}), real(0), real(1), real(1), array(k_unit_box), array({5})},
               bezier_expected(0.25, 0.25, 0.25, 0.0)),
    error_case(
        "hfbeziervolume",
        {array({0.5, 0.5, 0.5}), real(2), real(2), real(2), array(k_unit_box), array({1, 2, 3, 4})},
        "hfBezierVolume: weights array shorter than l*m*n"),
    error_case(
        "hfbeziervolume",
        {array({0.5, 0.5, 0.5}), real(1), real(1), real(1), array({0, 0, 0, 0, 1, 1}), array({2})},
        "division by zero"),
};

class PrimitivesTest : public ::testing::TestWithParam<LibraryCase> {};

TEST_P(PrimitivesTest, Value) { check_case(GetParam()); }

/// The interval form contains the point values around the same arguments (docs/interval.md).
TEST_P(PrimitivesTest, IntervalFormContainsPointValues) { check_interval_forms(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Table, PrimitivesTest, ::testing::ValuesIn(k_cases), case_name);

} // namespace
} // namespace hf::testing
