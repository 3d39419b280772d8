// The rules of the colour stroke styles without GL (host/render/pencil_colour.hpp, brush.hpp):
// - the brush's taper: a stroke's covered width near both ends is below its width at the middle,
//   and it is wider than the pencil's (whose 2 x 0.49 px band inks one pixel across);
// - the pencils: Table 1's strokes in the local colour, the cross strokes in a darker, bluer
//   shadow pencil; a stroke's ink runs from white (no pressure) to its pencil (full pressure);
// - the paper grain: the share of pixels the pencil skips (tooth 0) and takes fully (tooth 1)
//   lies within a band, and the grain is smooth over a pixel and varies over a block.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "host/render/brush.hpp"
#include "host/render/pencil_colour.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render {
namespace {

/// Pixels of column x (centres x + 0.5, y + 0.5) that the horizontal brush stroke from
/// (10, 40.5) to (70, 40.5) covers.
int covered_width(const BrushShape& shape, int x) {
    int count = 0;
    for (int y = 20; y < 60; ++y) {
        double u = 0.0;
        count += brush_covers(glm::dvec2(x + 0.5, y + 0.5), glm::dvec2(10.0, 40.5),
                              glm::dvec2(70.0, 40.5), shape, u)
                     ? 1
                     : 0;
    }
    return count;
}

TEST(BrushProfile, TapersAtBothEndsAndIsWiderThanThePencil) {
    int narrowest_widest = 1000;
    int widest_widest = 0;
    for (std::uint32_t b = 0; b < 40; ++b) {
        for (int k = 0; k < k_max_block_strokes; ++k) {
            const BrushShape shape = brush_shape(b, 3u * b + 1u, k, 1u);
            ASSERT_GE(shape.width, k_brush_width);
            ASSERT_LT(shape.width, k_brush_width + k_brush_width_range);
            // Columns 12 and 67: u = 0.04 and 0.96 of the 60 px stroke; column 40: u = 0.51.
            const int start = covered_width(shape, 12);
            const int middle = covered_width(shape, 40);
            const int end = covered_width(shape, 67);
            int widest = 0;
            for (int x = 10; x < 70; ++x) {
                widest = std::max(widest, covered_width(shape, x));
            }
            EXPECT_LT(start, middle) << b << " " << k;
            EXPECT_LT(end, middle) << b << " " << k;
            EXPECT_GE(widest, 3) << b << " " << k;
            narrowest_widest = std::min(narrowest_widest, widest);
            widest_widest = std::max(widest_widest, widest);
            EXPECT_EQ(covered_width(shape, 9), 0);
            EXPECT_EQ(covered_width(shape, 70), 0);
        }
    }
    std::printf("the widest column of a brush stroke covers %d to %d pixels\n", narrowest_widest,
                widest_widest);
    // The pencil inks one pixel of a column across a horizontal stroke.
    int pencil = 0;
    for (int y = 20; y < 60; ++y) {
        pencil += segment_distance(glm::dvec2(40.5, y + 0.5), glm::dvec2(10.0, 40.5),
                                   glm::dvec2(70.0, 40.5)) < k_stroke_half_width
                      ? 1
                      : 0;
    }
    EXPECT_EQ(pencil, 1);
}

TEST(BrushProfile, PressurePalesTowardsTheTips) {
    const BrushShape shape = brush_shape(5u, 7u, 0, 1u);
    EXPECT_DOUBLE_EQ(brush_profile(shape, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(brush_profile(shape, 1.0), 0.0);
    EXPECT_DOUBLE_EQ(brush_profile(shape, -0.1), 0.0);
    EXPECT_LT(brush_pressure(shape, 0.8, 0.99), brush_pressure(shape, 0.8, 0.4));
    EXPECT_DOUBLE_EQ(brush_pressure(shape, 0.8, 0.0), 0.8 * k_brush_pressure_floor);
}

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(PencilColour, ShadowPencilIsDarkerAndBluer) {
    for (const glm::dvec3 local :
         {glm::dvec3(0.9, 0.05, 0.1), glm::dvec3(0.72, 0.36, 0.16), glm::dvec3(0.2, 0.8, 0.3)}) {
        for (int k = 0; k < k_max_strokes; ++k) {
            EXPECT_EQ(pencil_colour(local, k), local);
        }
        for (int k = k_max_strokes; k < k_max_block_strokes; ++k) {
            const glm::dvec3 shadow = pencil_colour(local, k);
            EXPECT_LT(luminance(shadow), luminance(local));
            EXPECT_GT(shadow.b / (shadow.r + shadow.g + shadow.b),
                      local.b / (local.r + local.g + local.b));
        }
    }
    const glm::dvec3 pencil(0.9, 0.05, 0.1);
    EXPECT_EQ(stroke_rgb(pencil, 0.0), glm::dvec3(1.0));
    EXPECT_LT(glm::distance(stroke_rgb(pencil, 1.0), pencil), 1e-12);
    EXPECT_EQ(pencil_on_paper(pencil, 0.0), glm::dvec3(1.0));
    EXPECT_LT(glm::distance(pencil_on_paper(pencil, 1.0), pencil), 1e-12);
    EXPECT_DOUBLE_EQ(contour_colour(pencil).r, k_contour_shade * 0.9);
}

TEST(PaperGrain, SkipsAShareOfThePaperAndIsSmoothOverAPixel) {
    const int side = 256;
    int skipped = 0;
    int full = 0;
    double near = 0.0;
    double far = 0.0;
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            const double tooth = paper_tooth(glm::ivec2(x, y), 1u);
            skipped += tooth == 0.0 ? 1 : 0;
            full += tooth == 1.0 ? 1 : 0;
            const double grain = paper_grain(glm::ivec2(x, y), 1u);
            ASSERT_GE(grain, 0.0);
            ASSERT_LE(grain, 1.0);
            near += std::abs(paper_grain(glm::ivec2(x + 1, y), 1u) - grain);
            far += std::abs(paper_grain(glm::ivec2(x + 8, y), 1u) - grain);
        }
    }
    const double pixels = side * side;
    std::printf("tooth 0: %.3f, tooth 1: %.3f, mean step 1 px %.3f, 8 px %.3f\n", skipped / pixels,
                full / pixels, near / pixels, far / pixels);
    EXPECT_GT(skipped / pixels, 0.05);
    EXPECT_LT(skipped / pixels, 0.35);
    EXPECT_GT(full / pixels, 0.2);
    EXPECT_LT(full / pixels, 0.7);
    EXPECT_LT(near, 0.75 * far);
    // Another seed, another paper.
    int same = 0;
    for (int x = 0; x < side; ++x) {
        same += paper_grain(glm::ivec2(x, 0), 1u) == paper_grain(glm::ivec2(x, 0), 2u) ? 1 : 0;
    }
    EXPECT_LT(same, 4);
}

} // namespace
} // namespace hf::render
