// Region renders of the GPU renderer (issue 17, posters): the twin of
// tests/render/region_render_test.cpp. Every region of a tiling holds the whole render's pixels
// byte for byte (picture, hit mask, line ink, hit t), and the regions together its strokes and
// counters, at 600x600 on the regression models and 2048x2048 on two of them.
#include <algorithm>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/render/renderer.hpp"
#include "tests/render/region_checks.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// One row of the table: a model, a size, a style, what else differs from the defaults, and
/// the tile sides to cut the picture with.
struct GpuRegionCase {
    std::string name;
    std::string model;
    int size = 600;
    Style style = Style::Strokes;
    std::vector<int> tile_sizes{173, 250};
    std::function<void(RenderOptions&)> change = [](RenderOptions&) {};
};

void PrintTo(const GpuRegionCase& row, std::ostream* out) { *out << row.name; }

std::vector<GpuRegionCase> gpu_region_cases() {
    const Style styles[] = {Style::Shaded,  Style::Silhouette, Style::Dither8,
                            Style::Dither4, Style::Random,     Style::Strokes};
    std::vector<GpuRegionCase> cases;
    for (const std::string model : {"sphere", "cube", "chair", "gimbal"}) {
        for (Style style : styles) {
            cases.push_back({model + "_" + style_name(style), model, 600, style});
        }
    }
    // The heavy regression models, once each; and the posters' own size.
    cases.push_back({"ant_strokes", "ant", 600, Style::Strokes, {250}});
    cases.push_back({"tiger_strokes", "tiger", 600, Style::Strokes, {250}});
    cases.push_back({"sphere_strokes_2048", "sphere", 2048, Style::Strokes, {1000}});
    cases.push_back({"chair_dither8_2048", "chair", 2048, Style::Dither8, {1000}});
    // The options that widen the margin or take it away.
    cases.push_back(
        {"cube_strokes_paper_lines", "cube", 600, Style::Strokes, {173, 250}, [](RenderOptions& o) {
             o.lines = Lines::Paper;
         }});
    cases.push_back(
        {"gimbal_dither8_paper_lines", "gimbal", 600, Style::Dither8, {100}, [](RenderOptions& o) {
             o.lines = Lines::Paper;
         }});
    cases.push_back({"chair_silhouette_width_9_5",
                     "chair",
                     600,
                     Style::Silhouette,
                     {173},
                     [](RenderOptions& o) { o.line_width = 9.5; }});
    cases.push_back({"cube_strokes_long_crosshatch_screen",
                     "cube",
                     600,
                     Style::Strokes,
                     {173},
                     [](RenderOptions& o) {
                         o.stroke_length = 30;
                         o.crosshatch = true;
                         o.stroke_anchor = StrokeAnchor::Screen;
                     }});
    cases.push_back(
        {"chair_strokes_perspective", "chair", 600, Style::Strokes, {173}, [](RenderOptions& o) {
             o.perspective_fov = 40;
         }});
    return cases;
}

class GpuRegionTiling : public ::testing::TestWithParam<GpuRegionCase> {};

TEST_P(GpuRegionTiling, EveryTileIsTheWholeRendersCropAndTheTilesAddUp) {
    const GpuRegionCase& row = GetParam();
    std::string error;
    const std::optional<CompileResult> model = compile_project_model(row.model, error);
    ASSERT_TRUE(model) << error;
    std::optional<GpuSession> session = open_gpu_session(*model, GlApi::Egl, error);
    ASSERT_TRUE(session) << error;
    GpuRenderer& renderer = *session->renderer;

    RenderOptions options;
    options.style = row.style;
    options.width = row.size;
    options.height = row.size;
    options.azimuth = 30;
    options.elevation = 20;
    if (model->info.bbox) {
        options.bbox = *model->info.bbox;
    }
    row.change(options);
    const std::optional<RenderResult> whole = renderer.render(options, error);
    ASSERT_TRUE(whole) << error;
    ASSERT_GT(whole->stats.hits, 1000);
    if (options.style == Style::Strokes) {
        ASSERT_GT(whole->strokes.size(), 100u);
    }
    for (int tile_size : row.tile_sizes) {
        SCOPED_TRACE("tile size " + std::to_string(tile_size));
        RegionMerge merge;
        for (const ImageRegion& region : tile_regions(options.width, options.height, tile_size)) {
            const std::optional<RenderResult> part = renderer.render(options, region, error);
            ASSERT_TRUE(part) << error;
            EXPECT_TRUE(region_matches_whole(*whole, *part, region));
            EXPECT_TRUE(region_outlines_match(*part, region));
            merge.add(*part);
        }
        EXPECT_TRUE(same_strokes(whole->strokes, merge.strokes()));
        // Rays that llvmpipe's loop limit cut short go on in resumed draws, which repeat a few
        // steps; which rays are cut depends on how the driver groups fragments, which differs
        // between a window and the whole image. So the counters add up exactly only where no
        // ray was resumed; the picture is the same either way (above).
        const RenderStats& merged = merge.stats();
        if (std::max({whole->stats.pixel_draws, whole->stats.megapixel_draws, merged.pixel_draws,
                      merged.megapixel_draws}) == 1) {
            EXPECT_TRUE(same_counters(whole->stats, merged));
        } else {
            EXPECT_EQ(whole->stats.hits, merged.hits);
            EXPECT_EQ(whole->stats.pixels, merged.pixels);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Regions, GpuRegionTiling, ::testing::ValuesIn(gpu_region_cases()),
                         [](const ::testing::TestParamInfo<GpuRegionCase>& param_info) {
                             return param_info.param.name;
                         });

TEST(GpuRegion, ARegionNotInsideTheImageIsAnError) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("sphere", error);
    ASSERT_TRUE(model) << error;
    std::optional<GpuSession> session = open_gpu_session(*model, GlApi::Egl, error);
    ASSERT_TRUE(session) << error;
    GpuRenderer& renderer = *session->renderer;
    RenderOptions options;
    options.width = 64;
    options.height = 48;
    for (const ImageRegion& region : {ImageRegion{0, 0, 0, 10}, ImageRegion{-1, 0, 10, 10},
                                      ImageRegion{60, 0, 5, 10}, ImageRegion{0, 40, 10, 9}}) {
        error.clear();
        EXPECT_FALSE(renderer.render(options, region, error));
        EXPECT_EQ(error, "the region " + std::to_string(region.width) + "x" +
                             std::to_string(region.height) + " at " + std::to_string(region.x) +
                             "," + std::to_string(region.y) + " is not a part of the 64x48 image");
    }
    EXPECT_TRUE(renderer.render(options, ImageRegion{63, 47, 1, 1}, error)) << error;
}

} // namespace
} // namespace hf::render::test
