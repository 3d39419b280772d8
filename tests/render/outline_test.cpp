// The hit-mask boundary: closed loops along pixel edges whose signed area is the pixel count.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/cpu_reference/outline.hpp"
#include "tests/render/mask_rows.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render {
namespace {

/// Shoelace area, positive for loops that run clockwise on screen (y down).
double signed_area(const std::vector<glm::dvec2>& loop) {
    double area = 0;
    for (std::size_t k = 0; k + 1 < loop.size(); ++k) {
        area += loop[k].x * loop[k + 1].y - loop[k + 1].x * loop[k].y;
    }
    return area / 2;
}

TEST(Outline, OnePixel) {
    auto loops = trace_outlines(text_mask({"...", ".#.", "..."}), 3, 3);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0], (std::vector<glm::dvec2>{{1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}}));
}

TEST(Outline, DiagonalNeighboursAreSeparateAndHolesRunBackwards) {
    auto diagonal = trace_outlines(text_mask({"#.", ".#"}), 2, 2);
    ASSERT_EQ(diagonal.size(), 2u);
    EXPECT_DOUBLE_EQ(signed_area(diagonal[0]), 1);
    EXPECT_DOUBLE_EQ(signed_area(diagonal[1]), 1);

    auto ring = trace_outlines(text_mask({"####", "#..#", "####"}), 4, 3);
    ASSERT_EQ(ring.size(), 2u);
    double outer = std::max(signed_area(ring[0]), signed_area(ring[1]));
    double hole = std::min(signed_area(ring[0]), signed_area(ring[1]));
    EXPECT_DOUBLE_EQ(outer, 12);
    EXPECT_DOUBLE_EQ(hole, -2);
    for (const auto& loop : ring) {
        EXPECT_EQ(loop.front(), loop.back());
        EXPECT_EQ(loop.size(), 5u); // rectangles: four corners, collinear points dropped
    }
}

TEST(Outline, ImageBorderClosesTheLoop) {
    auto loops = trace_outlines(text_mask({"##", "##"}), 2, 2);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_DOUBLE_EQ(signed_area(loops[0]), 4);
}

TEST(Outline, SphereOutlineIsOneLoopAroundEveryHit) {
    const CompileResult model = test::compile_model("sphere.hf");
    const RenderResult result =
        render_cpu(model, test::options_for(model, Style::Silhouette, 120), 2);
    ASSERT_EQ(result.outlines.size(), 1u);
    EXPECT_DOUBLE_EQ(signed_area(result.outlines[0]), static_cast<double>(result.stats.hits));
    for (const glm::dvec2& point : result.outlines[0]) {
        EXPECT_NEAR(glm::length(point - glm::dvec2(60, 60)), 5.0 / (11.0 / 120), 1.5);
    }
}

} // namespace
} // namespace hf::render
