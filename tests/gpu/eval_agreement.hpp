#pragma once
// Sample points in a box, and the rule by which GPU and CPU values of a model agree.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/model_info.hpp"

namespace hf::test {

/// `count` points uniform in `box`, the same on every machine for the same `seed` (std::mt19937
/// bits mapped to [0, 1) by hand, since the standard distributions differ between libraries).
std::vector<glm::vec3> sample_points(const Bbox& box, int count, std::uint32_t seed);

/// Relative difference |gpu - cpu| / max(1, |cpu|) allowed where |cpu| > k_min_compared.
inline constexpr double k_max_relative_difference = 1e-4;
/// Values at most this large are not compared: near the surface a float shader loses all
/// relative precision to cancellation.
inline constexpr double k_min_compared = 1e-3;

/// What a comparison found.
struct Agreement {
    int points = 0;
    /// Points whose values were compared (|cpu| > k_min_compared, neither NaN).
    int compared = 0;
    /// NaN on both sides: agreement (both evaluations failed).
    int both_nan = 0;
    /// Points with |cpu| <= k_min_compared, not compared.
    int near_zero = 0;
    /// Points that disagree: NaN on one side only, or too large a relative difference.
    int mismatches = 0;
    /// Largest relative difference over the compared points.
    double max_difference = 0.0;
    /// The first few mismatches, one line each: point, GPU value, CPU value, difference.
    std::string report;
};

/// Compares `gpu` with `cpu` value by value (both as long as `points`).
Agreement compare_values(std::span<const glm::vec3> points, std::span<const float> gpu,
                         std::span<const double> cpu);

/// "1000 points: 998 compared, 0 both NaN, 2 near zero, 0 mismatches, largest relative
/// difference 3.1e-07".
std::string summary(const Agreement& agreement);

} // namespace hf::test
