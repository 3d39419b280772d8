// The marching of the CPU reference (docs/rendering.md, "Marching"): the grid helpers, and the
// default interval marching against the dense reference on every model of models/ and
// models/others/.
//
// The dense reference evaluates the CPU interpreter at up to ~2400 grid points a ray, and one
// evaluation of the tiger costs ~10 us, so a whole 300x300 picture per model is out of reach
// here (hours); the GPU test (tests/render_gpu/hit_mask_test.cpp) compares every pixel at
// 300x300. This test takes the rays of a 16 x 16 lattice of pixels spread over the 300x300
// picture, each started from the tile pass's bound of its own tile, as the renderer does.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/evaluator.hpp"
#include "host/cpu_reference/marching.hpp"
#include "host/cpu_reference/shading.hpp"
#include "tests/render/hit_mask_util.hpp"

namespace hf::render::test {
namespace {

struct GridCase {
    double t0, t1, h;
    int steps;
};

TEST(MarchingGrid, StepsCoverTheClippedRay) {
    const GridCase cases[] = {
        {0.0, 1.0, 0.25, 4}, {0.0, 1.1, 0.25, 5}, {2.0, 2.0, 0.25, 0}, {3.0, 3.1, 0.25, 1},
    };
    for (const GridCase& c : cases) {
        EXPECT_EQ(grid_steps(c.t0, c.t1, c.h), c.steps) << c.t0 << " " << c.t1 << " " << c.h;
        EXPECT_EQ(grid_point(c.t0, c.t1, c.h, 0), c.t0);
        EXPECT_EQ(grid_point(c.t0, c.t1, c.h, c.steps), c.t1);
    }
    EXPECT_DOUBLE_EQ(grid_point(0.0, 1.1, 0.25, 2), 0.5);
}

TEST(MarchingGrid, SegmentLevelIsTheAlignment) {
    const int cases[][2] = {{0, k_top_level}, {1, 0}, {2, 1}, {3, 0}, {4, 2},
                            {12, 2}, {4096, 12}, {8192, 12}};
    for (const auto& c : cases) {
        EXPECT_EQ(segment_level(c[0]), c[1]) << c[0];
    }
}

TEST(MarchingGrid, TileLevelFollowsTheTileWidth) {
    RenderOptions options;
    options.width = 600;
    options.height = 600;
    // [-10, 10]^3: D = 34.64, h = D / 4096, a tile is 4 * 20 / 600 wide: 15.8 h, 2^4 h -> a
    // quarter of it, level 2.
    const Camera camera(options);
    EXPECT_EQ(tile_level_for(camera, camera.diagonal_ / 4096), 2);
    options.width = 1200;
    options.height = 1200;
    EXPECT_EQ(tile_level_for(Camera(options), camera.diagonal_ / 4096), 1);
    options.width = 4800;
    options.height = 4800;
    EXPECT_EQ(tile_level_for(Camera(options), camera.diagonal_ / 4096), 0);
}

/// The dense reference's answer for the ray of image point (px, py), and the default
/// marching's, started from the bound of the tile that holds the point.
void compare_ray(hf::Evaluator& f, const RenderSetup& setup, double px, double py,
                 HitComparison& comparison, long long& dense_steps, long long& interval_work) {
    const Ray ray = setup.camera_.ray_at(px, py);
    double t0 = 0.0;
    double t1 = 0.0;
    glm::dvec3 entry_normal(0.0);
    if (!clip_to_box(ray, setup.camera_.box_min_, setup.camera_.box_max_, t0, t1, entry_normal)) {
        comparison.add(false, 0.0, false, 0.0, setup.camera_.diagonal_);
        return;
    }
    const MarchResult dense = march_dense(f, ray, t0, t1, setup.march_);
    const TileBound tile =
        tile_bound(f, setup.camera_, setup.march_, static_cast<int>(px) / k_tile_size,
                   static_cast<int>(py) / k_tile_size);
    const MarchResult interval = march(f, setup, ray, t0, t1, &tile);
    comparison.add(interval.hit, interval.t, dense.hit, dense.t, setup.camera_.diagonal_);
    dense_steps += dense.steps;
    interval_work += interval.steps + interval.intervals + tile.intervals;
}

void expect_interval_matches_dense(const hf::test::ModelCase& model_case,
                                   void (*adjust)(RenderOptions&)) {
    const CompileResult model = compile_render_case(model_case, false);
    RenderOptions options = case_options(model, Style::Silhouette, 300);
    adjust(options);
    const RenderSetup setup(options);
    ASSERT_EQ(setup.march_.marching, Marching::Interval) << "the default marching";
    hf::Evaluator f(model.program, options.params);
    HitComparison comparison;
    long long dense_steps = 0;
    long long interval_work = 0;
    constexpr int k_lattice = 16;
    for (int a = 0; a < k_lattice; ++a) {
        for (int b = 0; b < k_lattice; ++b) {
            const double px = std::floor((a + 0.5) * 300.0 / k_lattice) + 0.5;
            const double py = std::floor((b + 0.5) * 300.0 / k_lattice) + 0.5;
            compare_ray(f, setup, px, py, comparison, dense_steps, interval_work);
        }
    }
    std::cout << model_case.name << ": " << comparison << "; dense " << dense_steps
              << " evaluations, interval " << interval_work << " (points, intervals, tiles)\n";
    // On 256 rays, 99.9% means every ray.
    EXPECT_GE(comparison.agreement(), k_min_mask_agreement) << comparison;
    EXPECT_LE(comparison.max_depth_error, k_max_depth_error) << comparison;
}

class CpuIntervalMatchesDense : public testing::TestWithParam<hf::test::ModelCase> {};

TEST_P(CpuIntervalMatchesDense, DefaultView) {
    expect_interval_matches_dense(GetParam(), [](RenderOptions&) {});
}

TEST_P(CpuIntervalMatchesDense, PerspectiveOrbit) {
    expect_interval_matches_dense(GetParam(), [](RenderOptions& options) {
        options.perspective_fov = 35;
        options.azimuth = 30;
        options.elevation = 20;
    });
}

std::string case_name(const testing::TestParamInfo<hf::test::ModelCase>& info) {
    return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Models, CpuIntervalMatchesDense,
                         testing::ValuesIn(hf::test::render_model_cases()), case_name);

TEST(CpuIntervalMatchesDense, EveryFolderHasModels) {
    hf::test::expect_model_folders();
    EXPECT_GE(hf::test::render_model_cases().size(), 20u);
}

} // namespace
} // namespace hf::render::test
