// hf_model_interval on the GPU (docs/interval.md), through the interval probe, for every model:
// for random boxes in and around the model's box (tests/interval/boxes.hpp), every GPU value of
// hf_model that is not NaN at the box's corners, centre and random interior points lies within
// the GPU interval of the box. The GPU interval is also held against the CPU's
// (Evaluator::interval over the same float box): the two must overlap (both bound the same
// values up to float rounding), and the GPU may give up where the CPU does not on at most a few
// boxes (conditions decided differently at float precision).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "host/field_probe.hpp"
#include "tests/gpu/backends.hpp"
#include "tests/gpu/model_cases.hpp"
#include "tests/interval/boxes.hpp"

namespace hf::test {
namespace {

constexpr int k_boxes = 240;
constexpr int k_interior = 8;
constexpr std::uint64_t k_seed = 20240506;
/// Boxes where the GPU may give up although the CPU's interval is known.
constexpr double k_max_extra_give_up_fraction = 0.05;

bool unknown(double lo, double hi) { return lo == -INFINITY && hi == INFINITY; }

TEST(IntervalProbe, evaluates_boxes_in_order) {
    std::string error;
    const std::unique_ptr<host::GlContext> context = create_context(Backend::Egl, error);
    ASSERT_NE(context, nullptr) << error;
    std::optional<host::FieldProbe> probe = host::FieldProbe::create_interval(
        context->gl(),
        "float hf_model(vec3 p) { return p.x; }\n"
        "vec2 hf_model_interval(vec3 lo, vec3 hi) { return vec2(lo.x + 10.0 * lo.y, hi.z); }\n",
        error);
    ASSERT_TRUE(probe) << error;
    std::vector<glm::vec3> lo;
    std::vector<glm::vec3> hi;
    for (int i = 0; i < 70001; ++i) {
        lo.emplace_back(i % 7, i % 11, 0);
        hi.emplace_back(0, 0, i % 13);
    }
    const std::optional<std::vector<glm::vec2>> intervals =
        probe->evaluate_boxes(lo, hi, {}, error);
    ASSERT_TRUE(intervals) << error;
    ASSERT_EQ(intervals->size(), lo.size());
    for (std::size_t i = 0; i < lo.size(); ++i) {
        ASSERT_EQ((*intervals)[i].x, lo[i].x + 10.0f * lo[i].y) << "box " << i;
        ASSERT_EQ((*intervals)[i].y, hi[i].z) << "box " << i;
    }
}

class EglInterval : public testing::TestWithParam<ModelCase> {};

TEST_P(EglInterval, gpu_interval_contains_gpu_values) {
    const ModelCase& model = GetParam();
    const CompiledCase model_case = compile_case(model, true);
    ASSERT_TRUE(model_case.error.empty()) << model_case.error;
    const CompileResult& compiled = model_case.compiled;
    const std::vector<float>& params = model_case.params;
    std::string error;

    // Float boxes and float sample points inside them, the same for the GPU and the CPU.
    std::vector<glm::vec3> lo;
    std::vector<glm::vec3> hi;
    std::vector<glm::vec3> points;
    std::vector<std::size_t> first_point;
    HashStream hash(k_seed + 1);
    for (const Box& box : random_boxes(compiled.info.bbox.value_or(Bbox{}), k_boxes, k_seed)) {
        const glm::vec3 box_lo(box.lo);
        const glm::vec3 box_hi(box.hi);
        lo.push_back(box_lo);
        hi.push_back(box_hi);
        first_point.push_back(points.size());
        for (const glm::dvec3& p : box_samples(box, k_interior, hash)) {
            points.push_back(glm::clamp(glm::vec3(p), box_lo, box_hi));
        }
    }
    first_point.push_back(points.size());

    const std::unique_ptr<host::GlContext> context = create_context(Backend::Egl, error);
    ASSERT_NE(context, nullptr) << error;
    std::optional<std::vector<float>> values;
    std::optional<std::vector<glm::vec2>> intervals;
    // Milliseconds to build each probe and run it once (llvmpipe compiles at the first draw):
    // printed for information, not checked.
    double point_ms = 0.0;
    double interval_ms = 0.0;
    {
        const auto start = std::chrono::steady_clock::now();
        std::optional<host::FieldProbe> point_probe =
            host::FieldProbe::create(context->gl(), compiled.glsl, error);
        ASSERT_TRUE(point_probe) << error;
        values = point_probe->evaluate(points, params, error);
        ASSERT_TRUE(values) << error;
        const auto middle = std::chrono::steady_clock::now();
        std::optional<host::FieldProbe> interval_probe =
            host::FieldProbe::create_interval(context->gl(), compiled.glsl, error);
        ASSERT_TRUE(interval_probe) << error;
        intervals = interval_probe->evaluate_boxes(lo, hi, params, error);
        ASSERT_TRUE(intervals) << error;
        const auto end = std::chrono::steady_clock::now();
        point_ms = std::chrono::duration<double, std::milli>(middle - start).count();
        interval_ms = std::chrono::duration<double, std::milli>(end - middle).count();
    }

    Evaluator evaluator(compiled.program, std::vector<double>(params.begin(), params.end()));
    int checked = 0;
    int violations = 0;
    int gpu_known = 0;
    int extra_give_ups = 0;
    int disjoint = 0;
    std::ostringstream report;
    for (std::size_t b = 0; b < lo.size(); ++b) {
        const glm::vec2 gpu = (*intervals)[b];
        ASSERT_FALSE(std::isnan(gpu.x) || std::isnan(gpu.y)) << "box " << b;
        const Interval cpu = evaluator.interval(glm::dvec3(lo[b]), glm::dvec3(hi[b]));
        gpu_known += unknown(gpu.x, gpu.y) ? 0 : 1;
        if (unknown(gpu.x, gpu.y) && !unknown(cpu.lo, cpu.hi)) {
            ++extra_give_ups;
        }
        const double tolerance = 1e-4 * std::max({1.0, std::abs(cpu.lo), std::abs(cpu.hi)});
        if (std::isfinite(cpu.lo) && std::isfinite(cpu.hi) &&
            (gpu.y < cpu.lo - tolerance || gpu.x > cpu.hi + tolerance) && ++disjoint <= 5) {
            report << "box " << b << ": GPU [" << gpu.x << ", " << gpu.y << "] misses CPU ["
                   << cpu.lo << ", " << cpu.hi << "]\n";
        }
        for (std::size_t i = first_point[b]; i < first_point[b + 1]; ++i) {
            const float v = (*values)[i];
            if (std::isnan(v)) {
                continue;
            }
            ++checked;
            if (!(gpu.x <= v && v <= gpu.y) && ++violations <= 5) {
                const glm::vec3 p = points[i];
                report << "box " << b << " [" << lo[b].x << ", " << hi[b].x << "] x [" << lo[b].y
                       << ", " << hi[b].y << "] x [" << lo[b].z << ", " << hi[b].z << "]: GPU ["
                       << gpu.x << ", " << gpu.y << "] misses hf_model(" << p.x << ", " << p.y
                       << ", " << p.z << ") = " << v << "\n";
            }
        }
    }
    std::printf("%s: %d GPU values in %d boxes, %d GPU intervals known, %d violations, %d boxes "
                "given up on the GPU only, %d disjoint from the CPU; point probe %.0f ms, "
                "interval probe %.0f ms (build and first run)\n",
                model.name.c_str(), checked, k_boxes, gpu_known, violations, extra_give_ups,
                disjoint, point_ms, interval_ms);
    EXPECT_EQ(violations, 0) << report.str();
    EXPECT_EQ(disjoint, 0) << report.str();
    EXPECT_LE(extra_give_ups, k_max_extra_give_up_fraction * k_boxes) << report.str();
}

std::string case_name(const testing::TestParamInfo<ModelCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Models, EglInterval, testing::ValuesIn(all_model_cases()), case_name);

TEST(ModelFolders, exist) { expect_model_folders(); }

} // namespace
} // namespace hf::test
