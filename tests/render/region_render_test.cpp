// Region renders of the CPU reference (issue 17, posters): every region of a tiling holds the
// whole render's pixels byte for byte, and the regions together its strokes and counters.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "tests/render/region_checks.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {
namespace {

constexpr int k_width = 160;
constexpr int k_height = 120;
constexpr int k_threads = 2;

/// One row of the table: a model, a style and what else differs from the defaults.
struct RegionCase {
    std::string name;
    std::string model;
    Style style = Style::Strokes;
    std::function<void(RenderOptions&)> change = [](RenderOptions&) {};
};

/// The defaults of RenderOptions (--lines contour, surface-anchored form strokes) at 160x120,
/// seen from above and aside so that faces and creases do not line up with the pixel grid.
RenderOptions options_of(const CompileResult& model, const RegionCase& row) {
    RenderOptions options;
    options.style = row.style;
    options.width = k_width;
    options.height = k_height;
    options.azimuth = 30;
    options.elevation = 20;
    if (model.info.bbox) {
        options.bbox = *model.info.bbox;
    }
    row.change(options);
    return options;
}

std::vector<RegionCase> region_cases() {
    const std::vector<std::pair<std::string, Style>> styles = {
        {"shaded", Style::Shaded},   {"silhouette", Style::Silhouette},
        {"dither8", Style::Dither8}, {"dither4", Style::Dither4},
        {"random", Style::Random},   {"strokes", Style::Strokes}};
    std::vector<RegionCase> cases;
    for (const std::string model : {"sphere", "cube", "chair", "gimbal"}) {
        for (const auto& [style_name, style] : styles) {
            cases.push_back(RegionCase{model + "_" + style_name, model + ".hf", style});
        }
    }
    cases.push_back(RegionCase{"cube_strokes_paper_lines", "cube.hf", Style::Strokes,
                               [](RenderOptions& o) { o.lines = Lines::Paper; }});
    cases.push_back(RegionCase{"cube_silhouette_paper_lines", "cube.hf", Style::Silhouette,
                               [](RenderOptions& o) { o.lines = Lines::Paper; }});
    // No margin: the centre of a block a region owns may lie beyond its window.
    cases.push_back(RegionCase{"gimbal_dither8_paper_lines", "gimbal.hf", Style::Dither8,
                               [](RenderOptions& o) { o.lines = Lines::Paper; }});
    cases.push_back(RegionCase{"cube_dither8_width_9_5", "cube.hf", Style::Dither8,
                               [](RenderOptions& o) { o.line_width = 9.5; }});
    cases.push_back(RegionCase{"sphere_strokes_long_crosshatch", "sphere.hf", Style::Strokes,
                               [](RenderOptions& o) {
                                   o.stroke_length = 30;
                                   o.crosshatch = true;
                               }});
    cases.push_back(RegionCase{"cube_strokes_long_crosshatch_screen", "cube.hf", Style::Strokes,
                               [](RenderOptions& o) {
                                   o.stroke_length = 30;
                                   o.crosshatch = true;
                                   o.stroke_anchor = StrokeAnchor::Screen;
                               }});
    cases.push_back(RegionCase{"cube_strokes_screen_paper_direction", "cube.hf", Style::Strokes,
                               [](RenderOptions& o) {
                                   o.stroke_anchor = StrokeAnchor::Screen;
                                   o.stroke_direction = StrokeDirection::Paper;
                               }});
    cases.push_back(RegionCase{"cube_strokes_perspective", "cube.hf", Style::Strokes,
                               [](RenderOptions& o) { o.perspective_fov = 40; }});
    cases.push_back(
        RegionCase{"sphere_random_lipschitz", "sphere.hf", Style::Random, [](RenderOptions& o) {
                       o.marching = Marching::Lipschitz;
                       o.lipschitz = 30;
                   }});
    return cases;
}

/// Names the case in gtest's messages (not its bytes).
void PrintTo(const RegionCase& row, std::ostream* out) { *out << row.name; }

class RegionTiling : public ::testing::TestWithParam<RegionCase> {};

TEST_P(RegionTiling, EveryTileIsTheWholeRendersCropAndTheTilesAddUp) {
    const CompileResult model = compile_model(GetParam().model);
    const RenderOptions options = options_of(model, GetParam());
    const RenderResult whole = render_cpu(model, options, k_threads);
    ASSERT_GT(whole.stats.hits, 1000);
    if (options.style == Style::Strokes) {
        ASSERT_GT(whole.strokes.size(), 20u);
    }
    // 37 and 100 cut through mega-pixels and strokes; 64 runs along block edges.
    for (int tile_size : {37, 64, 100}) {
        SCOPED_TRACE("tile size " + std::to_string(tile_size));
        RegionMerge merge;
        for (const ImageRegion& region : tile_regions(k_width, k_height, tile_size)) {
            const RenderResult part = render_cpu(model, options, region, k_threads);
            EXPECT_TRUE(region_matches_whole(whole, part, region));
            EXPECT_TRUE(region_outlines_match(part, region));
            merge.add(part);
        }
        EXPECT_TRUE(same_strokes(whole.strokes, merge.strokes()));
        EXPECT_TRUE(same_counters(whole.stats, merge.stats()));
    }
}

INSTANTIATE_TEST_SUITE_P(Region, RegionTiling, ::testing::ValuesIn(region_cases()),
                         [](const ::testing::TestParamInfo<RegionCase>& param_info) {
                             return param_info.param.name;
                         });

// The whole render's counters are those of its rays, so that tiles can add up to them.
TEST(RegionStats, WholeRenderCountsEveryRay) {
    const CompileResult model = compile_model("gimbal.hf");
    RegionCase row{"gimbal", "gimbal.hf", Style::Dither4};
    const RenderOptions options = options_of(model, row);
    const RenderResult whole = render_cpu(model, options, k_threads);
    const long long blocks = static_cast<long long>((k_width / 4) * (k_height / 4));
    EXPECT_EQ(whole.stats.pixels, k_width * k_height);
    EXPECT_EQ(whole.stats.rays, whole.stats.pixels + blocks);
    EXPECT_GT(whole.stats.total_steps, whole.stats.rays);
    EXPECT_EQ(whole.stats.mean_steps,
              static_cast<double>(whole.stats.total_steps) / static_cast<double>(whole.stats.rays));
    // The tile pass and the rays' descent both evaluate intervals.
    EXPECT_GT(whole.stats.interval_evaluations, whole.stats.rays);
}

// An uneven tiling (one column, then a row strip, then the rest in odd rectangles) still adds up.
TEST(RegionStats, AnUnevenTilingAddsUpToTheWhole) {
    const CompileResult model = compile_model("gimbal.hf");
    RegionCase row{"gimbal", "gimbal.hf", Style::Strokes};
    const RenderOptions options = options_of(model, row);
    const RenderResult whole = render_cpu(model, options, k_threads);
    const std::vector<ImageRegion> tiling = {{0, 0, 1, k_height},
                                             {1, 0, k_width - 1, 3},
                                             {1, 3, 50, k_height - 3},
                                             {51, 3, k_width - 51, 61},
                                             {51, 64, k_width - 51, k_height - 64}};
    RegionMerge merge;
    for (const ImageRegion& region : tiling) {
        const RenderResult part = render_cpu(model, options, region, k_threads);
        EXPECT_TRUE(region_matches_whole(whole, part, region));
        merge.add(part);
    }
    EXPECT_TRUE(same_strokes(whole.strokes, merge.strokes()));
    EXPECT_TRUE(same_counters(whole.stats, merge.stats()));
    EXPECT_EQ(merge.stats().pixels, k_width * k_height);
}

TEST(RegionRender, WholeImageRegionIsTheWholeRender) {
    const CompileResult model = compile_model("cube.hf");
    RegionCase row{"cube", "cube.hf", Style::Strokes};
    const RenderOptions options = options_of(model, row);
    const RenderResult whole = render_cpu(model, options, k_threads);
    const RenderResult region = render_cpu(model, options, whole_image(options), k_threads);
    EXPECT_TRUE(region_matches_whole(whole, region, whole_image(options)));
    EXPECT_TRUE(same_strokes(whole.strokes, region.strokes));
    EXPECT_TRUE(same_counters(whole.stats, region.stats));
    EXPECT_TRUE(whole.outlines == region.outlines);
}

TEST(RegionRender, RegionNotInsideTheImageThrows) {
    const CompileResult model = compile_model("sphere.hf");
    RegionCase row{"sphere", "sphere.hf", Style::Shaded};
    const RenderOptions options = options_of(model, row);
    const std::vector<ImageRegion> bad = {{0, 0, 0, 10},
                                          {0, 0, 10, 0},
                                          {5, 5, -1, 10},
                                          {-1, 0, 10, 10},
                                          {0, -1, 10, 10},
                                          {k_width - 9, 0, 10, 10},
                                          {0, k_height - 9, 10, 10},
                                          {k_width, 0, 1, 1},
                                          {0, 0, k_width + 1, k_height}};
    for (const ImageRegion& region : bad) {
        EXPECT_THROW(render_cpu(model, options, region, 1), std::invalid_argument)
            << region.x << " " << region.y << " " << region.width << " " << region.height;
    }
    EXPECT_NO_THROW(render_cpu(model, options, ImageRegion{k_width - 1, k_height - 1, 1, 1}, 1));
}

} // namespace
} // namespace hf::render::test
