#pragma once
// Measures of drawn lines for the line tests (tests/render_gpu/lines_test.cpp) and the README's
// numbers: the width of the silhouette line measured along the normals of the outline.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "host/render/image.hpp"

namespace hf::render::test {

/// The silhouette width along one outline, over the samples that were measured.
struct WidthMeasure {
    int samples = 0;  ///< points measured
    int skipped = 0;  ///< points at corners of the outline (no normal to measure along)
    int junctions = 0; ///< points near an inner line (skip_junctions only)
    double min = std::numeric_limits<double>::infinity();
    double max = 0;
    double mean = 0;
    /// Points whose width is more than 1 pixel from the expected width (when one is given),
    /// with their width, for failure messages.
    std::vector<std::pair<glm::dvec2, double>> outliers;
};

/// A pixel darker than this is ink.
inline constexpr int k_ink_grey = 128;

/// Distance from q to the segment [a, b].
inline double distance_to_segment(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(q - (a + ab * t));
}

/// Centres of the ink pixels of `image` farther than `distance` from every outline: pixels of
/// inner lines (creases, contours inside the silhouette), not of the silhouette.
inline std::vector<glm::dvec2> inner_ink(const GreyImage& image,
                                         const std::vector<std::vector<glm::dvec2>>& outlines,
                                         double distance);

/// Point at arc length `s` along the closed polyline `line` (last point = first), whose
/// length is `length`; s wraps around.
inline glm::dvec2 point_along(const std::vector<glm::dvec2>& line, const std::vector<double>& arc,
                              double length, double s) {
    s = std::fmod(s, length);
    if (s < 0) {
        s += length;
    }
    const auto it = std::upper_bound(arc.begin(), arc.end(), s);
    const std::size_t k = std::clamp<std::size_t>(
        static_cast<std::size_t>(it - arc.begin()), 1, line.size() - 1);
    const double span = arc[k] - arc[k - 1];
    const double u = span > 0 ? (s - arc[k - 1]) / span : 0.0;
    return line[k - 1] + (line[k] - line[k - 1]) * u;
}

/// The width of the ink band inside the silhouette of `image`, measured along the inward
/// normals of `outlines` (the hit mask's boundary polylines of RenderResult, which keep the
/// solid on their right on screen): one point per pixel of arc length; at each, the outline
/// and its normal smoothed over +-`smooth` pixels of arc, and along that normal (from 1.5
/// pixels outside) the length of the first run of ink pixels, 0 when none starts within 1.5
/// pixels inside. Points where the outline turns by more than 30 degrees within +-smooth are
/// corners and skipped, as are outlines shorter than 8 smooth (specks). With `skip_junctions`
/// (which needs `expected`), points within 3 expected + 4 pixels of inner-line ink (ink
/// farther than 2 expected + 2 from every outline) are skipped too: where a crease or an inner
/// contour meets the outline, the ink runs on along it and no width is defined. A silhouette
/// up to twice too wide still counts as silhouette there, so it still fails.
inline WidthMeasure measure_silhouette_width(const GreyImage& image,
                                             const std::vector<std::vector<glm::dvec2>>& outlines,
                                             double expected = -1.0, bool skip_junctions = false,
                                             double smooth = 5.0, double max_width = 32.0) {
    WidthMeasure measure;
    const std::vector<glm::dvec2> inner =
        skip_junctions ? inner_ink(image, outlines, 2 * expected + 2) : std::vector<glm::dvec2>{};
    const double junction_radius = 3 * expected + 4;
    double total = 0;
    const double cos_corner = std::cos(30.0 * 3.14159265358979 / 180.0);
    for (const std::vector<glm::dvec2>& line : outlines) {
        if (line.size() < 3) {
            continue;
        }
        std::vector<double> arc(line.size(), 0.0);
        for (std::size_t k = 1; k < line.size(); ++k) {
            arc[k] = arc[k - 1] + glm::length(line[k] - line[k - 1]);
        }
        const double length = arc.back();
        if (length < 8 * smooth) {
            continue;
        }
        for (double s = 0.5; s < length; s += 1.0) {
            const glm::dvec2 b = point_along(line, arc, length, s);
            const glm::dvec2 before = b - point_along(line, arc, length, s - smooth);
            const glm::dvec2 after = point_along(line, arc, length, s + smooth) - b;
            if (glm::length(before) == 0 || glm::length(after) == 0 ||
                glm::dot(glm::normalize(before), glm::normalize(after)) < cos_corner) {
                ++measure.skipped;
                continue;
            }
            const glm::dvec2 t = glm::normalize(before + after);
            const glm::dvec2 inward(-t.y, t.x);
            // The smoothed outline: the mean of the staircase over +-smooth.
            glm::dvec2 centre(0.0);
            int count = 0;
            for (double u = -smooth; u <= smooth; u += 0.5, ++count) {
                centre += point_along(line, arc, length, s + u);
            }
            centre /= static_cast<double>(count);
            if (std::any_of(inner.begin(), inner.end(), [&](glm::dvec2 q) {
                    return glm::length(q - centre) < junction_radius;
                })) {
                ++measure.junctions;
                continue;
            }
            // From 1.5 pixels outside it inwards: the ink run's entry and exit.
            double entry = -1;
            double width = max_width;
            for (double d = -1.5; d < max_width; d += 0.02) {
                const glm::dvec2 q = centre + inward * d;
                const int x = static_cast<int>(std::floor(q.x));
                const int y = static_cast<int>(std::floor(q.y));
                const bool ink = x >= 0 && y >= 0 && x < image.width && y < image.height &&
                                 image.at(x, y) < k_ink_grey;
                if (entry < 0) {
                    if (ink) {
                        entry = d;
                    } else if (d > 1.5) {
                        width = 0; // no ink where the outline is: a gap
                        break;
                    }
                } else if (!ink) {
                    width = d - entry;
                    break;
                }
            }
            ++measure.samples;
            if (expected >= 0 && std::abs(width - expected) > 1.0) {
                measure.outliers.emplace_back(b, width);
            }
            total += width;
            measure.min = std::min(measure.min, width);
            measure.max = std::max(measure.max, width);
        }
    }
    measure.mean = measure.samples > 0 ? total / measure.samples : 0.0;
    return measure;
}

inline std::vector<glm::dvec2> inner_ink(const GreyImage& image,
                                         const std::vector<std::vector<glm::dvec2>>& outlines,
                                         double distance) {
    std::vector<glm::dvec2> inner;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (image.at(x, y) >= k_ink_grey) {
                continue;
            }
            const glm::dvec2 q(x + 0.5, y + 0.5);
            bool near = false;
            for (const std::vector<glm::dvec2>& line : outlines) {
                for (std::size_t k = 1; k < line.size() && !near; ++k) {
                    near = distance_to_segment(q, line[k - 1], line[k]) <= distance;
                }
                if (near) {
                    break;
                }
            }
            if (!near) {
                inner.push_back(q);
            }
        }
    }
    return inner;
}

} // namespace hf::render::test
