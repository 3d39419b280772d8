// The project's shader regression test: every model's generated GLSL, run on the GPU through
// the field probe, against the CPU evaluator at the same 1000 points of the model's box.
//
// Agreement (eval_agreement.hpp): both NaN agree; NaN on one side only is a failure; where
// |cpu| > 1e-3 the relative difference |gpu - cpu| / max(1, |cpu|) must be below 1e-4. The
// points are floats, converted to double for the CPU, so both evaluate the same point.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "host/field_probe.hpp"
#include "tests/gpu/backends.hpp"
#include "tests/gpu/eval_agreement.hpp"
#include "tests/gpu/model_cases.hpp"

namespace hf::test {
namespace {

constexpr int k_points = 1000;
constexpr std::uint32_t k_seed = 20040401;

/// Compiles `model`, evaluates it on `backend` and on the CPU, and expects agreement.
void expect_gpu_matches_cpu(const ModelCase& model, Backend backend) {
    const CompiledCase model_case = compile_case(model, true);
    ASSERT_TRUE(model_case.error.empty()) << model_case.error;
    const CompileResult& compiled = model_case.compiled;
    const std::vector<float>& params = model_case.params;
    std::string error;
    const std::vector<glm::vec3> points =
        sample_points(compiled.info.bbox.value_or(Bbox{}), k_points, k_seed);

    const std::unique_ptr<host::GlContext> context = create_context(backend, error);
    ASSERT_NE(context, nullptr) << error;
    std::optional<std::vector<float>> gpu;
    {
        std::optional<host::FieldProbe> probe =
            host::FieldProbe::create(context->gl(), compiled.glsl, error);
        ASSERT_TRUE(probe) << error;
        gpu = probe->evaluate(points, params, error);
    }
    ASSERT_TRUE(gpu) << error;

    Evaluator evaluator(compiled.program, std::vector<double>(params.begin(), params.end()));
    std::vector<double> cpu;
    for (const glm::vec3& p : points) {
        cpu.push_back(evaluator.value(glm::dvec3(p)));
    }

    const Agreement agreement = compare_values(points, *gpu, cpu);
    std::printf("%s on %s: %s\n", model.name.c_str(), context->describe().c_str(),
                summary(agreement).c_str());
    EXPECT_EQ(agreement.mismatches, 0) << summary(agreement) << "\n" << agreement.report;
    EXPECT_GT(agreement.compared, 0) << "no point was compared: " << summary(agreement);
}

TEST(ModelFolders, exist) { expect_model_folders(); }

std::string case_name(const testing::TestParamInfo<ModelCase>& info) { return info.param.name; }

class EglEval : public testing::TestWithParam<ModelCase> {};

TEST_P(EglEval, gpu_matches_cpu) { expect_gpu_matches_cpu(GetParam(), Backend::Egl); }

INSTANTIATE_TEST_SUITE_P(Models, EglEval, testing::ValuesIn(all_model_cases()), case_name);

class OsmesaEval : public testing::TestWithParam<ModelCase> {};

TEST_P(OsmesaEval, gpu_matches_cpu) { expect_gpu_matches_cpu(GetParam(), Backend::Osmesa); }

INSTANTIATE_TEST_SUITE_P(Models, OsmesaEval, testing::ValuesIn(osmesa_model_cases()), case_name);

} // namespace
} // namespace hf::test
