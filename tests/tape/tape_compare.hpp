#pragma once
// Compares a tape's PointEvaluator with the tree evaluator at points: the same failures, values
// bit-equal or within 1e-12 relative, the same attributes.

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"

namespace hf::test {

/// What comparing at a set of points found.
struct TapeComparison {
    int points = 0;
    int failed = 0;        ///< points where both evaluations fail
    int not_bit_equal = 0; ///< values (field or attributes) within 1e-12 but not bit-equal
    int mismatches = 0;    ///< points where they differ beyond that
    std::string first_mismatch;
};

/// Whether `a` and `b` are the same double, bit for bit (NaN equals NaN).
inline bool bit_equal(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

inline bool close(double a, double b) {
    return std::abs(a - b) <= 1e-12 * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

/// Evaluates both at every point of `points` and counts what it finds into `out`.
inline void compare_tape(Evaluator& evaluator, tape::PointEvaluator& tape,
                         const std::vector<glm::dvec3>& points, TapeComparison& out) {
    for (const glm::dvec3& p : points) {
        ++out.points;
        const double expected = evaluator.value(p);
        const double actual = tape.value(p);
        std::ostringstream why;
        bool inexact = false;
        if (std::isnan(expected) != std::isnan(actual)) {
            why << "f " << actual << " instead of " << expected
                << (tape.last_error() ? std::string(" (tape: ") + tape.last_error() + ")" : "");
        } else if (std::isnan(expected)) {
            ++out.failed;
            continue;
        } else if (!bit_equal(expected, actual)) {
            inexact = true;
            if (!close(expected, actual)) {
                why.precision(17);
                why << "f " << actual << " instead of " << expected;
            }
        }
        const auto want = evaluator.attributes();
        const auto got = tape.attributes();
        if (why.str().empty() && want.size() != got.size()) {
            why << got.size() << " attributes instead of " << want.size();
        }
        for (std::size_t k = 0; why.str().empty() && k < want.size(); ++k) {
            if (!bit_equal(want[k], got[k])) {
                inexact = true;
                if (!close(want[k], got[k])) {
                    why << "s[" << k + 1 << "] " << got[k] << " instead of " << want[k];
                }
            }
        }
        if (!why.str().empty()) {
            if (out.mismatches++ == 0) {
                std::ostringstream where;
                where.precision(17);
                where << "at (" << p.x << ", " << p.y << ", " << p.z << "): " << why.str();
                out.first_mismatch = where.str();
            }
        } else if (inexact) {
            ++out.not_bit_equal;
        }
    }
}

} // namespace hf::test
