// The default (interval) marching of the shaders against the dense reference of the shaders
// (--marching dense), every pixel of a 300x300 picture of every model of models/ and
// models/others/ (issue 5), 150x150 for the six whose dense reference is heavy (see
// k_heavy_models): hit/miss agrees on at least 99.9% of the pixels, and
// where both hit, the depths are within 1e-3 of the bbox diagonal. Also one perspective,
// orbited view of the chair, whose tile boxes are frustum slices.
//
// Both methods run in the same program on the same float grid, so conservative intervals make
// them agree exactly; a difference points at an interval that is not conservative (or at the
// descent). The dense scan goes on in resumed draws (GpuRenderer::dense_hits): in one draw,
// llvmpipe would end the rays of models with loops early (its 65535 loop iterations per shader
// invocation). The default marching must not be cut short at all.
// tests/render/marching_test.cpp does the same with the CPU reference on a lattice of rays.

#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/context/egl_context.hpp"
#include "host/render/camera.hpp"
#include "host/render/gpu_renderer.hpp"
#include "tests/render/hit_mask_util.hpp"

namespace hf::render::test {
namespace {

constexpr int k_size = 300;
constexpr int k_heavy_size = 150;

// The dense reference runs 4,096 evaluations a ray whatever the model; for these six it took 100
// to 305 s at 300x300 on llvmpipe (2 cores, CI of 2026-12-21), over half of the suite's time. At
// 150x150 (22,500 rays) they still cover every part of the model, at a quarter of the cost.
const std::set<std::string> k_heavy_models = {"models_ant",      "models_tiger",
                                              "models_convmesh", "models_convolution",
                                              "models_bezier",   "models_blobs"};

std::vector<hf::test::ModelCase> model_cases(bool heavy) {
    std::vector<hf::test::ModelCase> cases;
    for (hf::test::ModelCase& model : hf::test::render_model_cases()) {
        if ((k_heavy_models.count(model.name) > 0) == heavy) {
            cases.push_back(std::move(model));
        }
    }
    return cases;
}

void expect_gpu_interval_matches_dense(const hf::test::ModelCase& model_case, int size,
                                       void (*adjust)(RenderOptions&)) {
    const CompileResult model = compile_render_case(model_case, true);
    RenderOptions options = case_options(model, Style::Silhouette, size);
    adjust(options);
    std::string error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    ASSERT_TRUE(context) << error;
    std::optional<GpuRenderer> renderer = GpuRenderer::create(context->gl(), model, error);
    ASSERT_TRUE(renderer) << error;
    const std::optional<RenderResult> interval = renderer->render(options, error);
    ASSERT_TRUE(interval) << error;
    EXPECT_EQ(interval->stats.cut_short, 0) << "rays of the default marching were cut short";
    const std::optional<RenderResult> dense = renderer->dense_hits(options, error);
    ASSERT_TRUE(dense) << error;
    const HitComparison comparison =
        compare_hits(interval->hit_mask, interval->hit_t, dense->hit_mask, dense->hit_t,
                     Camera(options).diagonal_);
    ASSERT_EQ(comparison.rays, static_cast<long long>(size) * size);
    std::cout << model_case.name << ": " << comparison << "; evaluations per pixel: dense "
              << static_cast<double>(dense->stats.field_evaluations) / comparison.rays
              << ", interval "
              << static_cast<double>(interval->stats.field_evaluations) / comparison.rays << " + "
              << static_cast<double>(interval->stats.interval_evaluations) / comparison.rays
              << " intervals\n";
    EXPECT_GE(comparison.agreement(), k_min_mask_agreement) << comparison;
    EXPECT_LE(comparison.max_depth_error, k_max_depth_error) << comparison;
}

class GpuIntervalMatchesDense : public testing::TestWithParam<hf::test::ModelCase> {};

TEST_P(GpuIntervalMatchesDense, At300) {
    expect_gpu_interval_matches_dense(GetParam(), k_size, [](RenderOptions&) {});
}

class HeavyGpuIntervalMatchesDense : public testing::TestWithParam<hf::test::ModelCase> {};

TEST_P(HeavyGpuIntervalMatchesDense, At150) {
    expect_gpu_interval_matches_dense(GetParam(), k_heavy_size, [](RenderOptions&) {});
}

std::string case_name(const testing::TestParamInfo<hf::test::ModelCase>& info) {
    return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Models, GpuIntervalMatchesDense, testing::ValuesIn(model_cases(false)),
                         case_name);
INSTANTIATE_TEST_SUITE_P(Models, HeavyGpuIntervalMatchesDense, testing::ValuesIn(model_cases(true)),
                         case_name);

TEST(ModelFolders, exist) { hf::test::expect_model_folders(); }

TEST(HeavyModels, are_all_in_the_folders) {
    EXPECT_EQ(model_cases(true).size(), k_heavy_models.size())
        << "a name in k_heavy_models is not a model of models/ or models/others/";
}

TEST(GpuIntervalMatchesDenseViews, ChairPerspectiveOrbit) {
    const hf::test::ModelCase chair{"chair", std::string(HFSKETCH_MODELS_DIR) + "/chair.hf", ""};
    expect_gpu_interval_matches_dense(chair, k_size, [](RenderOptions& options) {
        options.perspective_fov = 35;
        options.azimuth = 30;
        options.elevation = 20;
    });
}

} // namespace
} // namespace hf::render::test
