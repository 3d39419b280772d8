// Table 1, the dither count, the stroke offsets and directions, and the segment distance.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "host/render/bayer.hpp"
#include "host/render/hash.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render {
namespace {

TEST(StrokeRules, TableOneBoundaries) {
    struct Case {
        int black;
        int strokes;
    };
    for (Case c : {Case{0, 0}, Case{9, 0}, Case{10, 1}, Case{32, 1}, Case{33, 2}, Case{48, 2},
                   Case{49, 3}, Case{64, 3}}) {
        EXPECT_EQ(strokes_for_black_count(c.black), c.strokes) << "black " << c.black;
    }
}

TEST(StrokeRules, BlackCountIsTheNumberOfD8EntriesAboveI) {
    for (double intensity = -1.0; intensity <= 65.0; intensity += 0.125) {
        int expected = 0;
        for (int d : k_bayer8) {
            expected += d > intensity ? 1 : 0;
        }
        EXPECT_EQ(black_count(intensity), expected) << "I = " << intensity;
    }
    EXPECT_EQ(black_count(64.0), 0);
    EXPECT_EQ(black_count(0.0), 63);
    EXPECT_EQ(black_count(54.0), 9);
    EXPECT_EQ(black_count(53.999), 10);
}

TEST(StrokeRules, OffsetsFollowTheFormula) {
    const glm::dvec2 s = glm::normalize(glm::dvec2(3, 4));
    const glm::dvec2 p(-s.y, s.x);
    EXPECT_EQ(stroke_offset(0, s, 5, 7, 1), glm::dvec2(0.0));
    for (int k : {1, 2}) {
        const double u1 = hash01(5, 7, 1 + 2 * k);
        const double u2 = hash01(5, 7, 2 + 2 * k);
        const glm::dvec2 offset = stroke_offset(k, s, 5, 7, 1);
        const double across = glm::dot(offset, p);
        EXPECT_NEAR(across, (k == 1 ? 1 : -1) * (2.5 + u1), 1e-12);
        EXPECT_NEAR(glm::dot(offset, s), (u2 - 0.5) * 2, 1e-12);
        EXPECT_GE(std::abs(across), 2.5);
        EXPECT_LT(std::abs(across), 3.5);
    }
}

TEST(StrokeRules, DirectionIsAlongTheIsophote) {
    const glm::dvec3 v(0, 0, -1);
    const glm::dvec3 right(1, 0, 0);
    const glm::dvec3 up(0, 1, 0);
    // Normal facing +x: the isophote runs vertically on screen.
    glm::dvec2 s = stroke_direction(v, glm::dvec3(1, 0, 0), right, up);
    EXPECT_NEAR(std::abs(s.y), 1, 1e-15);
    EXPECT_NEAR(s.x, 0, 1e-15);
    // A normal with screen projection (nx, -ny) (y down) is perpendicular to the stroke.
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
    s = stroke_direction(v, n, right, up);
    EXPECT_NEAR(glm::length(s), 1, 1e-15);
    EXPECT_NEAR(glm::dot(s, glm::dvec2(n.x, -n.y)), 0, 1e-15);
    // Facing the viewer: no direction, the fallback (1, 0).
    EXPECT_EQ(stroke_direction(v, -v, right, up), glm::dvec2(1, 0));
}

/// Angle between two undirected screen directions, degrees.
double undirected_degrees(glm::dvec2 a, glm::dvec2 b) {
    const double c = std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
    return std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979;
}

TEST(StrokeRules, HatchAngleIsAnticlockwiseOnTheImage) {
    EXPECT_NEAR(glm::distance(hatch_screen_direction(0), glm::dvec2(1, 0)), 0, 1e-15);
    // y grows downwards: 90 degrees points up the image.
    EXPECT_NEAR(glm::distance(hatch_screen_direction(90), glm::dvec2(0, -1)), 0, 1e-15);
    const double h = std::sqrt(0.5);
    EXPECT_NEAR(glm::distance(hatch_screen_direction(45), glm::dvec2(h, -h)), 0, 1e-15);
}

// Issue 16: near a normal along the view, the form direction must not depend on which way
// float noise tilts the normal. The rule it replaces (a tangent from the axis least aligned
// with n) turned by 90 degrees between n = (e, 2e, 1) and n = (2e, e, 1), however small e.
TEST(StrokeRules, FormDirectionIsContinuousWhereTheSurfaceFacesTheViewer) {
    const glm::dvec3 v(0, 0, -1);
    const glm::dvec3 right(1, 0, 0);
    const glm::dvec3 up(0, 1, 0);
    for (const double angle : {45.0, 0.0, 100.0}) {
        const glm::dvec2 hatch = hatch_screen_direction(angle);
        EXPECT_LT(undirected_degrees(form_direction(v, -v, right, up, hatch), hatch), 1e-9);
        for (const double e : {1e-7, 1e-5, 1e-3}) {
            for (const glm::dvec2 tilt : {glm::dvec2(1, 2), glm::dvec2(2, 1), glm::dvec2(-1, 2),
                                          glm::dvec2(2, -1), glm::dvec2(-1, -1)}) {
                const glm::dvec3 n = glm::normalize(glm::dvec3(e * tilt, 1.0));
                EXPECT_LT(undirected_degrees(form_direction(v, n, right, up, hatch), hatch), 0.1)
                    << "angle " << angle << ", n = (" << n.x << ", " << n.y << ", " << n.z << ")";
            }
        }
    }
}

// Turned away from the viewer by more than 30 degrees (|s_screen| >= 0.5), form strokes are the
// paper's; between, the direction turns smoothly: small steps of the normal, small turns.
TEST(StrokeRules, FormDirectionFollowsSAwayFromTheViewerAndTurnsSmoothly) {
    const glm::dvec3 v(0, 0, -1);
    const glm::dvec3 right(1, 0, 0);
    const glm::dvec3 up(0, 1, 0);
    const glm::dvec2 hatch = hatch_screen_direction(45);
    for (const double tilt : {31.0, 45.0, 80.0}) {
        const double a = tilt * 3.14159265358979 / 180.0;
        const glm::dvec3 n(std::sin(a) * 0.6, std::sin(a) * 0.8, std::cos(a));
        EXPECT_LT(undirected_degrees(form_direction(v, n, right, up, hatch),
                                     stroke_direction(v, n, right, up)),
                  1e-9)
            << "tilt " << tilt;
    }
    // Along a meridian of normals that does not pass the blend's one vanishing point (the
    // screen direction of n across the hatch), 0.01 degree steps turn the stroke by little.
    glm::dvec2 previous = form_direction(v, -v, right, up, hatch);
    for (double tilt = 0.01; tilt < 40.0; tilt += 0.01) {
        const double a = tilt * 3.14159265358979 / 180.0;
        const glm::dvec3 n(std::sin(a), 0.0, std::cos(a));
        const glm::dvec2 d = form_direction(v, n, right, up, hatch);
        EXPECT_LT(undirected_degrees(d, previous), 0.2) << "tilt " << tilt;
        previous = d;
    }
}

TEST(StrokeRules, SegmentDistance) {
    const glm::dvec2 a(0, 0);
    const glm::dvec2 b(4, 0);
    EXPECT_DOUBLE_EQ(segment_distance({2, 0.3}, a, b), 0.3);
    EXPECT_DOUBLE_EQ(segment_distance({7, 4}, a, b), 5);
    EXPECT_DOUBLE_EQ(segment_distance({-3, -4}, a, b), 5);
    EXPECT_DOUBLE_EQ(segment_distance({1, 1}, a, a), std::sqrt(2.0));
}

TEST(StrokeRules, GreyIsPalerWhenBrighter) {
    EXPECT_DOUBLE_EQ(stroke_grey(0), 0);
    EXPECT_DOUBLE_EQ(stroke_grey(1), 0.75);
    EXPECT_LT(stroke_grey(0.2), stroke_grey(0.6));
}

} // namespace
} // namespace hf::render
