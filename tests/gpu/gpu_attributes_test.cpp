// The model's attributes on the GPU (hf_model_attributes, docs/semantics-attributes.md): the
// coloured toy's s against the reference interpreter's at its 200 points, and the s of the
// attribute models of tests/attributes/ against the CPU evaluator's at 1000 points of their box.
//
// Agreement: both NaN agree; otherwise |gpu - cpu| <= 1e-4 max(1, |cpu|) for every element,
// zero included (attribute values are not the differences of nearly equal numbers that make the
// field's values near its surface imprecise).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "host/field_probe.hpp"
#include "tests/gpu/backends.hpp"
#include "tests/gpu/eval_agreement.hpp"
#include "tests/gpu/model_cases.hpp"

namespace hf::test {
namespace {

namespace fs = std::filesystem;

const fs::path k_attributes = HFSKETCH_ATTRIBUTES_DIR;
constexpr int k_points = 1000;
constexpr std::uint32_t k_seed = 20040401;

double tolerance(double expected) { return 1e-4 * std::max(1.0, std::abs(expected)); }

bool agree(float gpu, double expected) {
    if (std::isnan(expected) || std::isnan(gpu)) {
        return std::isnan(expected) && std::isnan(gpu);
    }
    return std::abs(static_cast<double>(gpu) - expected) <= tolerance(expected);
}

/// The length of the main object's s (1 when it has none).
std::size_t s_length(const CompiledCase& model) {
    const CheckedProgram& program = *model.compiled.program;
    return static_cast<std::size_t>(
        program.program.objects[static_cast<std::size_t>(program.main_object)].s_length);
}

/// The model's s at `points` on the GPU (EGL), s_length floats per point.
std::vector<float> gpu_attributes(const CompiledCase& model, const std::vector<glm::vec3>& points) {
    std::string error;
    const std::unique_ptr<host::GlContext> context = create_context(Backend::Egl, error);
    EXPECT_NE(context, nullptr) << error;
    if (!context) {
        return {};
    }
    std::optional<host::FieldProbe> probe =
        host::FieldProbe::create_attributes(context->gl(), model.compiled.glsl, error);
    EXPECT_TRUE(probe) << error;
    if (!probe) {
        return {};
    }
    std::optional<std::vector<float>> values =
        probe->evaluate_attributes(points, model.params, static_cast<int>(s_length(model)), error);
    EXPECT_TRUE(values) << error;
    return values.value_or(std::vector<float>{});
}

CompiledCase compile_attribute_model(const std::string& file) {
    CompiledCase model = compile_case(ModelCase{"attributes", k_attributes / file, ""}, true);
    EXPECT_TRUE(model.error.empty()) << model.error;
    return model;
}

TEST(GpuAttributes, ColouredToyMatchesTheReference) {
    const CompiledCase model = compile_attribute_model("coloured_toy.hf");
    ASSERT_TRUE(model.error.empty());
    std::ifstream point_file(k_attributes / "coloured_toy.pts");
    std::ifstream reference(k_attributes / "coloured_toy.sref");
    ASSERT_TRUE(point_file && reference) << "cannot read " << k_attributes.string();
    std::vector<glm::vec3> points;
    std::vector<double> expected;
    std::string line;
    while (std::getline(point_file, line)) {
        std::istringstream fields(line);
        glm::vec3 p;
        fields >> p.x >> p.y >> p.z;
        points.push_back(p);
        for (int k = 0; k < 3; ++k) {
            double value = 0;
            ASSERT_TRUE(reference >> value) << "coloured_toy.sref is shorter than the points";
            expected.push_back(value);
        }
    }
    ASSERT_EQ(points.size(), 200u);
    const std::vector<float> gpu = gpu_attributes(model, points);
    ASSERT_EQ(gpu.size(), expected.size());
    int matched = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        bool point_ok = true;
        for (std::size_t k = 0; k < 3; ++k) {
            const bool ok = agree(gpu[3 * i + k], expected[3 * i + k]);
            EXPECT_TRUE(ok) << "s[" << k + 1 << "] at point " << i << ": GPU " << gpu[3 * i + k]
                            << ", reference " << expected[3 * i + k];
            point_ok = point_ok && ok;
        }
        matched += point_ok ? 1 : 0;
    }
    std::printf("coloured_toy on the GPU: %d of %zu points match the reference\n", matched,
                points.size());
}

class GpuAttributesMatchCpu : public testing::TestWithParam<const char*> {};

TEST_P(GpuAttributesMatchCpu, at_points_of_the_box) {
    const CompiledCase model = compile_attribute_model(GetParam());
    ASSERT_TRUE(model.error.empty());
    const std::vector<glm::vec3> points =
        sample_points(model.compiled.info.bbox.value_or(Bbox{}), k_points, k_seed);
    const std::vector<float> gpu = gpu_attributes(model, points);
    Evaluator evaluator(model.compiled.program,
                        std::vector<double>(model.params.begin(), model.params.end()));
    const std::size_t length = s_length(model);
    ASSERT_EQ(gpu.size(), points.size() * length);
    int mismatches = 0;
    int nonzero = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        evaluator.value(glm::dvec3(points[i]));
        const std::span<const double> cpu = evaluator.attributes();
        ASSERT_EQ(cpu.size(), length);
        for (std::size_t k = 0; k < length; ++k) {
            nonzero += cpu[k] != 0.0 ? 1 : 0;
            if (!agree(gpu[i * length + k], cpu[k]) && ++mismatches <= 10) {
                ADD_FAILURE() << "s[" << k + 1 << "] at (" << points[i].x << ", " << points[i].y
                              << ", " << points[i].z << "): GPU " << gpu[i * length + k] << ", CPU "
                              << cpu[k];
            }
        }
    }
    EXPECT_EQ(mismatches, 0);
    // The comparison means something only where the model writes its s.
    EXPECT_GE(nonzero, static_cast<int>(points.size()));
    std::printf("%s: %zu values of s, %d mismatches, %d nonzero\n", GetParam(),
                points.size() * length, mismatches, nonzero);
}

std::string model_name(const testing::TestParamInfo<const char*>& param) {
    return fs::path(param.param).stem().string();
}

INSTANTIATE_TEST_SUITE_P(Models, GpuAttributesMatchCpu,
                         testing::Values("coloured_toy.hf", "attribute_mix.hf", "callee_copy.hf",
                                         "noise_colours.hf"),
                         model_name);

TEST(GpuAttributes, ACalleesWritesStayInItsCopy) {
    const CompiledCase model = compile_attribute_model("callee_copy.hf");
    ASSERT_TRUE(model.error.empty());
    const std::vector<float> gpu = gpu_attributes(model, {glm::vec3(0.0f)});
    ASSERT_EQ(gpu.size(), 3u);
    EXPECT_EQ(gpu[0], 0.0f);
    EXPECT_EQ(gpu[1], 1.0f);
    EXPECT_EQ(gpu[2], 0.0f);
}

TEST(GpuAttributes, OnlyAModelWithSHasTheEntry) {
    const CompiledCase with_s = compile_attribute_model("coloured_toy.hf");
    EXPECT_NE(with_s.compiled.glsl.find("float hf_model_attributes(vec3 p"), std::string::npos);
    const CompiledCase without_s =
        compile_case(ModelCase{"models", fs::path(HFSKETCH_MODELS_DIR) / "sphere.hf", ""}, true);
    ASSERT_TRUE(without_s.error.empty()) << without_s.error;
    EXPECT_EQ(without_s.compiled.glsl.find("hf_model_attributes"), std::string::npos);
}

} // namespace
} // namespace hf::test
