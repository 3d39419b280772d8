// The watercolour twin functions (host/render/watercolour.hpp) on their own: the value noise is
// continuous, in [0, 1) and hits its lattice values; the pigment keeps a colour's hue and only
// deepens it with density; the wash is lighter where the light is strong; the boundary search
// finds the nearest texel that ends a wash (a miss or another colour: its edge) and the nearest
// step in its light (a second wash over it), and ignores what lies outside the image.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "host/render/hash.hpp"
#include "host/render/watercolour.hpp"

namespace hf::render {
namespace {

TEST(WatercolourNoise, InRangeAndContinuousAcrossLatticeFaces) {
    for (int k = 0; k < 200; ++k) {
        const glm::dvec3 q(0.37 * k - 30.0, 0.11 * k - 7.0, -0.23 * k + 5.0);
        const double v = value_noise(q, 7u);
        EXPECT_GE(v, 0.0);
        EXPECT_LT(v, 1.0);
    }
    // Across the lattice face x = 3 the value moves by no more than its slope allows.
    for (double y = -2.0; y < 2.0; y += 0.173) {
        const double below = value_noise(glm::dvec3(3.0 - 1e-9, y, 0.4), 7u);
        const double above = value_noise(glm::dvec3(3.0 + 1e-9, y, 0.4), 7u);
        EXPECT_NEAR(below, above, 1e-8);
    }
    // At a lattice point the noise is that point's hash value.
    const double corner = value_noise(glm::dvec3(-4.0, 2.0, 9.0), 7u);
    EXPECT_DOUBLE_EQ(corner, hash01(static_cast<std::uint32_t>(-4), hash(2u, 9u, 7u), 7u));
    EXPECT_NE(value_noise(glm::dvec3(0.5), 7u), value_noise(glm::dvec3(0.5), 8u));
}

TEST(WatercolourPaper, TextureInRangeAndPaperOffWhite) {
    for (int j = 0; j < 20; ++j) {
        for (int i = 0; i < 20; ++i) {
            const double paper = paper_texture(i, j, 3u);
            EXPECT_GE(paper, 0.0);
            EXPECT_LT(paper, 1.0);
        }
    }
    const glm::dvec3 paper = paper_colour(0.5);
    EXPECT_GT(paper.r, paper.g);
    EXPECT_GT(paper.g, paper.b);
    EXPECT_GT(paper.b, 0.85);
}

TEST(WatercolourPigment, KeepsTheHueAndDeepensWithDensity) {
    const glm::dvec3 paper(1.0);
    const glm::dvec3 colour(0.72, 0.36, 0.16);
    // Density 1: the colour (times 0.9, the absorbance's k).
    const glm::dvec3 one = pigment_colour(colour, 1.0, paper);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(one[c], 0.9 * colour[c], 1e-12);
    }
    // More density: every channel darker, their order kept; none: the paper.
    const glm::dvec3 deep = pigment_colour(colour, 2.0, paper);
    EXPECT_LT(deep.r, one.r);
    EXPECT_LT(deep.g, one.g);
    EXPECT_LT(deep.b, one.b);
    EXPECT_GT(deep.r, deep.g);
    EXPECT_GT(deep.g, deep.b);
    EXPECT_EQ(pigment_colour(colour, 0.0, paper), paper);
}

TEST(WatercolourDensity, LighterWhereTheLightIsStrong) {
    EXPECT_LT(wash_density(1.0, 0.5, 0.5, 0.5), wash_density(0.5, 0.5, 0.5, 0.5));
    EXPECT_LT(wash_density(0.5, 0.5, 0.5, 0.5), wash_density(0.0, 0.5, 0.5, 0.5));
    // Granulation, blotches and the paper each add density where they are high.
    EXPECT_LT(wash_density(0.5, 0.2, 0.5, 0.5), wash_density(0.5, 0.8, 0.5, 0.5));
    EXPECT_LT(wash_density(0.5, 0.5, 0.2, 0.5), wash_density(0.5, 0.5, 0.8, 0.5));
    EXPECT_LT(wash_density(0.5, 0.5, 0.5, 0.2), wash_density(0.5, 0.5, 0.5, 0.8));
    // Granulation counts more in a deep wash than in a light one.
    const double light_spread = wash_density(1.0, 0.8, 0.5, 0.5) / wash_density(1.0, 0.2, 0.5, 0.5);
    const double deep_spread = wash_density(0.0, 0.8, 0.5, 0.5) / wash_density(0.0, 0.2, 0.5, 0.5);
    EXPECT_GT(deep_spread, light_spread);
}

/// A 21 x 21 neighbourhood of one colour and light 0.6 whose column 15 and beyond miss and whose
/// rows 16 and below are darker by 1.5 k_wash_light_step (another face).
struct Target {
    std::optional<WashTexel> operator()(int x, int y) const {
        if (x < 0 || y < 0 || x > 20 || y > 20) {
            return std::nullopt;
        }
        if (x >= 15) {
            return WashTexel{};
        }
        return WashTexel{glm::dvec4(0.5, 0.4, 0.3, 1.0),
                         y >= 16 ? 0.6 - 1.5 * k_wash_light_step : 0.6};
    }
};

TEST(WatercolourBoundary, DistancesToTheWashsEdgeAndToAStepInItsLight) {
    const Target target;
    auto at = [&](int x, int y) {
        return wash_boundary_distances(*target(x, y),
                                       [&](int dx, int dy) { return target(x + dx, y + dy); });
    };
    constexpr double none = k_wash_radius + 1.0;
    EXPECT_EQ(at(12, 5), glm::dvec2(3.0, none));
    EXPECT_EQ(at(14, 5), glm::dvec2(1.0, none));
    // Beyond the radius: none found.
    EXPECT_EQ(at(5, 5), glm::dvec2(none, none));
    // The image's edge (x < 0) ends no wash.
    EXPECT_EQ(at(0, 5), glm::dvec2(none, none));
    // The step in the light, from either side; the miss beyond it is an edge.
    EXPECT_EQ(at(5, 13), glm::dvec2(none, 3.0));
    EXPECT_EQ(at(5, 18), glm::dvec2(none, 3.0));
    EXPECT_EQ(at(13, 15), glm::dvec2(2.0, 1.0));
}

TEST(WatercolourBoundary, WhatEndsAWash) {
    const WashTexel centre{glm::dvec4(0.5, 0.4, 0.3, 1.0), 0.6};
    auto texel = [](double red, double hit, double light) {
        return WashTexel{glm::dvec4(red, 0.4, 0.3, hit), light};
    };
    // Another colour is an edge; one within the tolerance is not.
    EXPECT_EQ(wash_ending(texel(0.5 + 1.5 * k_wash_tolerance, 1.0, 0.6), centre), WashEnding::Edge);
    EXPECT_EQ(wash_ending(texel(0.5 + 0.5 * k_wash_tolerance, 1.0, 0.6), centre), WashEnding::None);
    // A miss is an edge, whatever its light.
    EXPECT_EQ(wash_ending(texel(0.5, 0.0, 1.0), centre), WashEnding::Edge);
    // A step in the light is a step; a gentle change (a curved surface's shading) is not.
    EXPECT_EQ(wash_ending(texel(0.5, 1.0, 0.6 + 1.5 * k_wash_light_step), centre),
              WashEnding::Step);
    EXPECT_EQ(wash_ending(texel(0.5, 1.0, 0.6 - 0.5 * k_wash_light_step), centre),
              WashEnding::None);
}

TEST(WatercolourPixel, PaperAtTheBoundaryAndPigmentInside) {
    WashPixel pixel;
    pixel.light = 0.5;
    pixel.colour = glm::dvec3(0.2, 0.4, 0.8);
    pixel.p = glm::dvec3(0.3, -0.2, 0.1);
    pixel.i = 4;
    pixel.j = 9;
    constexpr double none = k_wash_radius + 1.0;
    // At the edge (distance 0) the pulled-in edge always covers the pixel: paper.
    pixel.boundary = glm::dvec2(0.0, none);
    EXPECT_EQ(watercolour_pixel(pixel, 0.01, 3.0, 1u), paper_colour(paper_texture(4, 9, 1u)));
    // Far inside: a blue wash, darker nearer the edge (the wet edge) and nearer a step in the
    // light (the wet edge of the wash over it), which leaves no paper even at 1 pixel.
    pixel.boundary = glm::dvec2(none, none);
    const glm::dvec3 inside = watercolour_pixel(pixel, 0.01, 3.0, 1u);
    EXPECT_GT(inside.b, inside.r);
    pixel.boundary = glm::dvec2(k_wobble_pixels + 0.5, none);
    const glm::dvec3 edge = watercolour_pixel(pixel, 0.01, 3.0, 1u);
    EXPECT_LT(edge.r, inside.r);
    pixel.boundary = glm::dvec2(none, 1.0);
    const glm::dvec3 step = watercolour_pixel(pixel, 0.01, 3.0, 1u);
    EXPECT_LT(step.r, edge.r);
}

} // namespace
} // namespace hf::render
