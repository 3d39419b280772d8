// The CPU evaluator against the reference interpreter's values (tests/reference/) at points of the
// models written by others (models/others/).

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "tests/data_files.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

const fs::path k_reference = HFSKETCH_REFERENCE_DIR;
const fs::path k_models = HFSKETCH_OTHERS_MODELS_DIR;

std::vector<std::string> reference_names() {
    std::vector<std::string> names;
    for (const fs::path& values : test::data_files(k_reference, ".ref")) {
        names.push_back(values.stem().string());
    }
    return names;
}

class ReferenceModel : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceModel, CpuEvaluatorMatchesReferenceValues) {
    const std::string name = GetParam();
    std::string error;
    const auto source =
        read_source_file((k_models / (name + ".hf")).string(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.object = name == "paulbourke_HF_prog_CSGobj" ? "csgobj" : "";
    const CompileResult result = compile(*source, options);
    ASSERT_TRUE(result.ok) << format_diagnostics(*source, result.diagnostics);
    Evaluator evaluator(result.program, {});

    std::ifstream points(k_reference / (name + ".pts"));
    std::ifstream values(k_reference / (name + ".ref"));
    ASSERT_TRUE(points && values) << "cannot read " << (k_reference / name).string() << ".pts/.ref";
    std::string point_line;
    std::string value_text;
    int compared = 0;
    while (std::getline(points, point_line) && values >> value_text) {
        std::istringstream fields(point_line);
        glm::dvec3 p;
        fields >> p.x >> p.y >> p.z;
        const double value = evaluator.value(p);
        if (value_text == "error") {
            EXPECT_TRUE(std::isnan(value)) << name << " at " << point_line;
        } else {
            const double expected = std::stod(value_text);
            EXPECT_NEAR(value, expected, 1e-4 * std::max(1.0, std::abs(expected)))
                << name << " at " << point_line;
        }
        ++compared;
    }
    EXPECT_EQ(compared, 200) << name;
}

INSTANTIATE_TEST_SUITE_P(Others, ReferenceModel, ::testing::ValuesIn(reference_names()),
                         [](const auto& test_info) { return test_info.param; });

// Without its data folder the suite above has no cases; this test says what is missing.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ReferenceModel);

TEST(ReferenceModel, EveryModelWrittenByOthersHasReferenceValues) {
    test::expect_data_folder(k_reference, ".ref", "the reference interpreter's values");
    test::expect_data_folder(k_models, ".hf", "the models written by others");
    std::vector<std::string> models;
    for (const fs::path& model : test::data_files(k_models, ".hf")) {
        models.push_back(model.stem().string());
    }
    EXPECT_EQ(reference_names(), models);
    EXPECT_EQ(reference_names().size(), 8u);
}

} // namespace
} // namespace hf
