#include "tests/gpu/eval_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace hf::test {
namespace {

/// Mismatches listed in Agreement::report.
constexpr int k_reported_mismatches = 10;

} // namespace

std::vector<glm::vec3> sample_points(const Bbox& box, int count, std::uint32_t seed) {
    std::mt19937 bits(seed);
    const auto coordinate = [&](int axis) {
        const double unit = static_cast<double>(bits() >> 8) / 16777216.0; // 24 bits in [0, 1)
        return static_cast<float>(box.min[axis] + unit * (box.max[axis] - box.min[axis]));
    };
    std::vector<glm::vec3> points;
    for (int i = 0; i < count; ++i) {
        const float x = coordinate(0);
        const float y = coordinate(1);
        const float z = coordinate(2);
        points.emplace_back(x, y, z);
    }
    return points;
}

Agreement compare_values(std::span<const glm::vec3> points, std::span<const float> gpu,
                         std::span<const double> cpu) {
    Agreement result;
    result.points = static_cast<int>(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double g = gpu[i];
        const double c = cpu[i];
        double difference = 0.0;
        if (std::isnan(g) && std::isnan(c)) {
            ++result.both_nan;
            continue;
        }
        if (std::isnan(g) || std::isnan(c)) {
            difference = NAN;
        } else if (std::abs(c) <= k_min_compared) {
            ++result.near_zero;
            continue;
        } else {
            ++result.compared;
            difference = g == c ? 0.0 : std::abs(g - c) / std::max(1.0, std::abs(c));
            // NaN (inf - inf) must not hide: fmax would drop it, so compare by hand.
            if (!(difference <= result.max_difference)) {
                result.max_difference = difference;
            }
            if (difference < k_max_relative_difference) {
                continue;
            }
        }
        if (result.mismatches++ < k_reported_mismatches) {
            char line[200];
            std::snprintf(line, sizeof line,
                          "  at (%.9g, %.9g, %.9g): gpu %.9g, cpu %.17g, relative difference %g\n",
                          points[i].x, points[i].y, points[i].z, g, c, difference);
            result.report += line;
        }
    }
    return result;
}

std::string summary(const Agreement& agreement) {
    char difference_text[32];
    std::snprintf(difference_text, sizeof difference_text, "%.2g", agreement.max_difference);
    return std::to_string(agreement.points) + " points: " + std::to_string(agreement.compared) +
           " compared, " + std::to_string(agreement.both_nan) + " both NaN, " +
           std::to_string(agreement.near_zero) + " near zero, " +
           std::to_string(agreement.mismatches) + " mismatches, largest relative difference " +
           difference_text;
}

} // namespace hf::test
