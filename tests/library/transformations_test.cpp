// LIBRARY.md section 4: space transformations. Each case gives the point array after the call.
// Expected values are worked out by hand from the formulas.

#include <cmath>
#include <numbers>

#include "library_case.hpp"

namespace hf::testing {
namespace {

constexpr double k_pi = std::numbers::pi;
constexpr double k_tol = 1e-12;

const LibraryCase k_cases[] = {
    mapping_case("hfscale3d", {array({2, 4, 6}), real(2), real(4), real(3)}, {1, 1, 2}),
    error_case("hfscale3d", {array({2, 4, 6}), real(2), real(0), real(3)}, "division by zero"),
    mapping_case("hfshift3d", {array({1, 2, 3}), real(1), real(1), real(1)}, {0, 1, 2}),
    // Only elements 1..3 change in a longer array.
    mapping_case("hfshift3d", {array({1, 2, 3, 7}), real(1), real(1), real(1)}, {0, 1, 2, 7}),
    // (Y, Z) <- (Y cos + Z sin, -Y sin + Z cos) at 90 degrees.
    mapping_case("hfrotate3dx", {array({1, 1, 0}), real(k_pi / 2)}, {1, 0, -1}, k_tol),
    mapping_case("hfrotate3dy", {array({1, 0, 0}), real(k_pi / 2)}, {0, 0, 1}, k_tol),
    mapping_case("hfrotate3dz", {array({1, 0, 0}), real(k_pi / 2)}, {0, -1, 0}, k_tol),
    mapping_case("hfrotate3dz", {array({1, 2, 5}), real(0)}, {1, 2, 5}),
    // Halfway between angle 0 and pi: a quarter turn.
    mapping_case("hftwistx", {array({1, 1, 0}), real(0), real(2), real(0), real(k_pi)}, {1, 0, -1},
                 k_tol),
    mapping_case("hftwisty", {array({1, 1, 0}), real(0), real(2), real(0), real(k_pi)}, {0, 1, 1},
                 k_tol),
    mapping_case("hftwistz", {array({1, 0, 1}), real(0), real(2), real(0), real(k_pi)}, {0, -1, 1},
                 k_tol),
    // Unclamped: at z = 4 the angle is 2 pi.
    mapping_case("hftwistz", {array({1, 0, 4}), real(0), real(2), real(0), real(k_pi)}, {1, 0, 4},
                 k_tol),
    error_case("hftwistz", {array({1, 0, 1}), real(1), real(1), real(0), real(k_pi)},
               "division by zero"),
    mapping_case("hfstretch3d", {array({3, 3, 3}), array({1, 1, 1}), real(2), real(4), real(1)},
                 {2, 1.5, 3}),
    error_case("hfstretch3d", {array({3, 3, 3}), array({1, 1, 1}), real(0), real(4), real(1)},
               "division by zero"),
    // Scale 2 halfway between s1 = 1 and s2 = 3.
    mapping_case("hftaperx", {array({1, 2, 4}), real(0), real(2), real(1), real(3)}, {1, 1, 2}),
    mapping_case("hftaperx", {array({-1, 2, 4}), real(0), real(2), real(1), real(3)}, {-1, 2, 4}),
    mapping_case("hftaperx", {array({5, 3, 6}), real(0), real(2), real(1), real(3)}, {5, 1, 2}),
    mapping_case("hftaperx", {array({1, 2, 4}), real(0), real(2), real(0), real(0)}, {1, 2, 4}),
    mapping_case("hftapery", {array({2, 1, 4}), real(0), real(2), real(1), real(3)}, {1, 1, 2}),
    mapping_case("hftaperz", {array({2, 4, 1}), real(0), real(2), real(1), real(3)}, {1, 2, 1}),
    // Delta = (1, 0, 0), e = (-1 / (2 (1 + 1)), 0, 0), rho = 0.25: w = 0.75^3 / 1.25.
    mapping_case("hfspacemapcubic",
                 {array({0, 0, 0}), array({0, 0, 0}), array({1, 0, 0}), array({2, 2, 2})},
                 {-0.421875 / 1.25, 0, 0}),
    // rho = 1 and rho > 1: no displacement.
    mapping_case("hfspacemapcubic",
                 {array({5, 0, 0}), array({0, 0, 0}), array({1, 0, 0}), array({2, 2, 2})},
                 {5, 0, 0}),
    mapping_case("hfspacemapcubic",
                 {array({10, 0, 0}), array({0, 0, 0}), array({1, 0, 0}), array({2, 2, 2})},
                 {10, 0, 0}),
    // Two displacements applied one after the other: the second along y, rho = 0.25 again.
    mapping_case("hfspacemapcubic",
                 {array({0, 0, 0}), array({0, 0, 0, -0.3375, 0, 0}),
                  array({1, 0, 0, -0.3375, 1, 0}), array({2, 2, 2, 2, 2, 2})},
                 {-0.3375, -0.3375, 0}),
    error_case("hfspacemapcubic",
               {array({0, 0, 0}), array({0, 0, 0}), array({1, 0, 0}), array({0, 2, 2})},
               "division by zero"),
    mapping_case("hfspacemapexp",
                 {array({0, 0, 0}), array({0, 0, 0}), array({1, 0, 0}), array({2, 2, 2})},
                 {-std::exp(-0.0625), 0, 0}),
    mapping_case("hfspacemapexp",
                 {array({9, 0, 0}), array({0, 0, 0}), array({1, 0, 0}), array({2, 2, 2})},
                 {9 - std::exp(-4.0), 0, 0}),
};

class TransformationsTest : public ::testing::TestWithParam<LibraryCase> {};

TEST_P(TransformationsTest, Mapping) { check_case(GetParam()); }

/// The interval form contains the point values around the same arguments (docs/interval.md).
TEST_P(TransformationsTest, IntervalFormContainsPointValues) { check_interval_forms(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Table, TransformationsTest, ::testing::ValuesIn(k_cases), case_name);

} // namespace
} // namespace hf::testing
