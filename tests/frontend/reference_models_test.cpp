// The CPU evaluator against the reference interpreter's values (../shared/hyperfun/reference).

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

const fs::path k_shared = HFSKETCH_SHARED_DIR;

std::vector<std::string> reference_names() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(k_shared / "hyperfun" / "reference")) {
        if (entry.path().extension() == ".ref") {
            names.push_back(entry.path().stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

class ReferenceModel : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceModel, CpuEvaluatorMatchesReferenceValues) {
    const std::string name = GetParam();
    std::string error;
    const auto source =
        read_source_file((k_shared / "hyperfun" / "models" / (name + ".hf")).string(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.object = name == "paulbourke_HF_prog_CSGobj" ? "csgobj" : "";
    const CompileResult result = compile(*source, options);
    ASSERT_TRUE(result.ok) << format_diagnostics(*source, result.diagnostics);
    Evaluator evaluator(result.program, {});

    std::ifstream points(k_shared / "hyperfun" / "reference" / (name + ".pts"));
    std::ifstream values(k_shared / "hyperfun" / "reference" / (name + ".ref"));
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

INSTANTIATE_TEST_SUITE_P(Shared, ReferenceModel, ::testing::ValuesIn(reference_names()),
                         [](const auto& test_info) { return test_info.param; });

TEST(ReferenceModel, AllSharedModelsHaveReferenceValues) {
    EXPECT_EQ(reference_names().size(), 8u);
}

} // namespace
} // namespace hf
