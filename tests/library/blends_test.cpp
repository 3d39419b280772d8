// LIBRARY.md section 5: blends. Expected values are worked out by hand from the formulas.

#include <cmath>

#include "library_case.hpp"

namespace hf::testing {
namespace {

const LibraryCase k_cases[] = {
    // bump = 1 / (1 + (1/1)^2 + (2/2)^2) = 1/3.
    value_case("hfblenduni", {real(1), real(2), real(1), real(1), real(2)},
               3.0 + std::sqrt(5.0) + 1.0 / 3.0),
    value_case("hfblendint", {real(1), real(2), real(1), real(1), real(2)},
               3.0 - std::sqrt(5.0) + 1.0 / 3.0),
    // a0 < 0 removes material: bump = -2 / (1 + 0 + 0) on both surfaces.
    value_case("hfblendint", {real(0), real(0), real(-2), real(1), real(1)}, -2.0),
    error_case("hfblenduni", {real(1), real(2), real(1), real(0), real(2)}, "division by zero"),
};

class BlendsTest : public ::testing::TestWithParam<LibraryCase> {};

TEST_P(BlendsTest, Value) { check_case(GetParam()); }

/// The interval form contains the point values around the same arguments (docs/interval.md).
TEST_P(BlendsTest, IntervalFormContainsPointValues) { check_interval_forms(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Table, BlendsTest, ::testing::ValuesIn(k_cases), case_name);

} // namespace
} // namespace hf::testing
