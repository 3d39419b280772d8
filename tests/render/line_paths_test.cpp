// The pen paths of --svg: line ink thinned to centre lines, traced as polylines of the ink's
// width, and ordered for short pen travel.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/render/line_paths.hpp"
#include "host/render/path_order.hpp"
#include "tests/render/mask_rows.hpp"

namespace hf::render {
namespace {

TEST(LinePaths, LonePixelIsADot) {
    const std::vector<LinePath> paths = trace_line_paths(text_mask({"...", ".#.", "..."}), 3, 3);
    ASSERT_EQ(paths.size(), 1u);
    ASSERT_EQ(paths[0].points.size(), 1u);
    EXPECT_EQ(paths[0].points[0], glm::dvec2(1.5, 1.5));
    EXPECT_EQ(paths[0].width, 1.0);
}

TEST(LinePaths, TwoPixelBandIsOnePathBetweenItsRows) {
    // Rows 2 and 3 inked from x = 1 to 10: the centre line is y = 3 (between the rows' centres
    // 2.5 and 3.5), 2 pixels wide.
    const std::vector<LinePath> paths = trace_line_paths(text_mask({
                                                             "............",
                                                             "............",
                                                             ".##########.",
                                                             ".##########.",
                                                             "............",
                                                             "............",
                                                         }),
                                                         12, 6);
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_NEAR(paths[0].width, 2.0, 0.1);
    ASSERT_GE(paths[0].points.size(), 4u);
    // Away from its ends, every point lies on the band's centre line.
    for (std::size_t k = 1; k + 1 < paths[0].points.size(); ++k) {
        EXPECT_NEAR(paths[0].points[k].y, 3.0, 1e-9) << "point " << k;
    }
}

TEST(LinePaths, RingIsOneClosedLoop) {
    const std::vector<LinePath> paths = trace_line_paths(text_mask({
                                                             "..............",
                                                             ".############.",
                                                             ".#..........#.",
                                                             ".#..........#.",
                                                             ".#..........#.",
                                                             ".#..........#.",
                                                             ".#..........#.",
                                                             ".#..........#.",
                                                             ".############.",
                                                             "..............",
                                                         }),
                                                         14, 10);
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_EQ(paths[0].points.front(), paths[0].points.back());
    EXPECT_NEAR(paths[0].width, 1.0, 0.1);
}

TEST(LinePaths, CrossingIsFourRunsFromTheJunction) {
    const std::vector<LinePath> paths = trace_line_paths(text_mask({
                                                             ".......",
                                                             "...#...",
                                                             "...#...",
                                                             ".#####.",
                                                             "...#...",
                                                             "...#...",
                                                             ".......",
                                                         }),
                                                         7, 7);
    EXPECT_EQ(paths.size(), 4u);
}

TEST(PathOrder, NearestEndpointFirstAndReversed) {
    // Drawn as given, the pen goes (0,0) -> (100,0), back to (1,0), and so on.
    std::vector<LinePath> paths = {
        LinePath{{{100, 0}, {100, 10}}, 1},
        LinePath{{{2, 10}, {1, 0}}, 1},
        LinePath{{{50, 10}, {50, 20}}, 1},
    };
    const double given = pen_travel(paths);
    order_paths(paths);
    ASSERT_EQ(paths.size(), 3u);
    // First the path with the end nearest (0, 0), reversed to start there.
    EXPECT_EQ(paths[0].points.front(), glm::dvec2(1, 0));
    EXPECT_EQ(paths[1].points.front(), glm::dvec2(50, 10));
    EXPECT_EQ(paths[2].points.front(), glm::dvec2(100, 10));
    EXPECT_LT(pen_travel(paths), given);
}

} // namespace
} // namespace hf::render
