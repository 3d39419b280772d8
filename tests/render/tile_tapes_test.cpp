// Per-tile tapes (host/render/tile_tapes.hpp): every tile's tape has the whole tape's sign along
// the tile's rays through the bbox, and models of unions and intersections get shorter tapes.

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "host/render/camera.hpp"
#include "host/render/tile_tapes.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {
namespace {

bool inside(tape::PointEvaluator& f, const glm::dvec3& p) {
    const double value = f.value(p);
    return !std::isnan(value) && value >= 0.0;
}

struct Case {
    const char* model;
    /// Largest mean of the tiles' instructions over the whole tape's (measured, with room).
    double most_kept;
};

class TileTapes : public testing::TestWithParam<Case> {};

TEST_P(TileTapes, keep_the_sign_along_the_tiles_rays) {
    const CompileResult model = compile_model(std::string(GetParam().model) + ".hf");
    const RenderOptions options = options_for(model, Style::Strokes, 64);
    const tape::LowerResult lowered = tape::lower(*model.program, options.params);
    ASSERT_TRUE(lowered.tape) << lowered.reason;
    const Camera camera(options);
    TileTapeSettings settings;
    settings.tile_size = 8;
    settings.coarse_factor = 2;
    settings.pad = camera.diagonal_ * 0x1p-16;
    settings.threads = 2;
    const ImageRegion window{0, 0, options.width, options.height};
    const render::TileTapes tiles = build_tile_tapes(*lowered.tape, camera, window, settings);
    ASSERT_EQ(tiles.tape_of_tile.size(), static_cast<std::size_t>(tiles.tiles_x * tiles.tiles_y));
    tape::PointEvaluator whole(*lowered.tape);
    int compared = 0;
    int inside_points = 0;
    for (int ty = 0; ty < tiles.tiles_y; ++ty) {
        for (int tx = 0; tx < tiles.tiles_x; ++tx) {
            const tape::Tape& own =
                tiles.tapes[tiles.tape_of_tile[static_cast<std::size_t>(ty * tiles.tiles_x + tx)]];
            tape::PointEvaluator tile(own);
            // Rays through the tile's corners and centre, 40 points each through the bbox.
            for (int r = 0; r < 5; ++r) {
                const double px = tx * 8 + (r == 4 ? 4.0 : (r & 1) * 7.99);
                const double py = ty * 8 + (r == 4 ? 4.0 : (r >> 1) * 7.99);
                const Ray ray = camera.ray_at(px, py);
                double t0 = 0.0;
                double t1 = 0.0;
                glm::dvec3 normal;
                if (!clip_to_box(ray, camera.box_min_, camera.box_max_, t0, t1, normal)) {
                    continue;
                }
                for (int k = 0; k <= 40; ++k) {
                    const glm::dvec3 p = ray.origin + ray.direction * (t0 + (t1 - t0) * k / 40.0);
                    const bool want = inside(whole, p);
                    EXPECT_EQ(inside(tile, p), want)
                        << "tile " << tx << "," << ty << " at " << p.x << " " << p.y << " " << p.z;
                    ++compared;
                    inside_points += want ? 1 : 0;
                }
            }
        }
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(inside_points, 10);
    const double mean = static_cast<double>(tiles.instructions_over_tiles()) /
                        static_cast<double>(tiles.tape_of_tile.size());
    const double kept = mean / static_cast<double>(lowered.tape->instructions.size());
    std::printf("%s: %zu instructions, tiles %.1f on average (%.2f), %zu distinct tapes\n",
                GetParam().model, lowered.tape->instructions.size(), mean, kept,
                tiles.tapes.size());
    EXPECT_LE(kept, GetParam().most_kept);
}

INSTANTIATE_TEST_SUITE_P(Models, TileTapes,
                         testing::Values(Case{"chair", 0.7}, Case{"loops", 0.55},
                                         Case{"gimbal", 0.9}, Case{"sphere", 1.0}),
                         [](const testing::TestParamInfo<Case>& param) {
                             return std::string(param.param.model);
                         });

} // namespace
} // namespace hf::render::test
