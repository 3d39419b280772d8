// The golden form names library files instead of holding their text, and gives the same text
// back: what the golden comparison of glsl_emitter_test.cpp rests on.

#include <gtest/gtest.h>

#include "tests/frontend/golden_glsl.hpp"

namespace hf::test {
namespace {

const LibraryFiles k_library = {
    {"core.glsl", "float hf_nan() {\n    return 0.0;\n}\n"},
    {"math.glsl", "float hf_abs(float v) {\n    return abs(v);\n}\n"},
    {"math_more.glsl", "float hf_abs(float v) {\n    return abs(v);\n}\nfloat hf_one() {\n"
                       "    return 1.0;\n}\n"},
    {"no_newline.glsl", "float hf_model(vec3 p) {"},
    {"sum.glsl", "float hf_sumHF_SUFFIX(float a[HF_LEN_0]) {\n    return a[HF_LEN_0 - 1];\n}\n"},
};

TEST(GoldenGlsl, NamesEachLibraryFileAndKeepsTheModelsCode) {
    const std::string glsl = "// Generated.\n\nfloat hf_nan() {\n    return 0.0;\n}\n\n"
                             "float hf_abs(float v) {\n    return abs(v);\n}\n\n"
                             "float hf_model(vec3 p) {\n    return hf_abs(p.x);\n}\n";
    const std::string golden = golden_from_glsl(glsl, k_library);
    EXPECT_EQ(golden, "// Generated.\n\n// golden: glsl/library/core.glsl\n\n"
                      "// golden: glsl/library/math.glsl\n\n"
                      "float hf_model(vec3 p) {\n    return hf_abs(p.x);\n}\n");
    std::string error;
    EXPECT_EQ(glsl_from_golden(golden, k_library, error), glsl) << error;
}

TEST(GoldenGlsl, TakesTheLongestFileThatFits) {
    const std::string glsl = "float hf_abs(float v) {\n    return abs(v);\n}\nfloat hf_one() {\n"
                             "    return 1.0;\n}\nvoid main() {}";
    const std::string golden = golden_from_glsl(glsl, k_library);
    EXPECT_EQ(golden, "// golden: glsl/library/math_more.glsl\nvoid main() {}");
    std::string error;
    EXPECT_EQ(glsl_from_golden(golden, k_library, error), glsl) << error;
}

TEST(GoldenGlsl, NamesATemplateWithWhatItsPlaceholdersStandFor) {
    const std::string glsl = "float hf_sum_4(float a[4]) {\n    return a[4 - 1];\n}\n"
                             "float hf_sum_4(float a[5]) {\n    return a[4 - 1];\n}\n";
    const std::string golden = golden_from_glsl(glsl, k_library);
    // The second is not an instance: HF_LEN_0 would stand for 5 and 4.
    EXPECT_EQ(golden, "// golden: glsl/library/sum.glsl HF_SUFFIX=_4 HF_LEN_0=4\n"
                      "float hf_sum_4(float a[5]) {\n    return a[4 - 1];\n}\n");
    std::string error;
    EXPECT_EQ(glsl_from_golden(golden, k_library, error), glsl) << error;
    EXPECT_FALSE(
        glsl_from_golden("// golden: glsl/library/sum.glsl HF_SUFFIX=_4\n", k_library, error));
    EXPECT_EQ(error, "the golden does not give every placeholder of glsl/library/sum.glsl");
}

TEST(GoldenGlsl, AChangedLibraryFileChangesTheText) {
    LibraryFiles changed = k_library;
    changed["math.glsl"] = "float hf_abs(float v) {\n    return v < 0.0 ? -v : v;\n}\n";
    const std::string golden = "// golden: glsl/library/math.glsl\n";
    std::string error;
    EXPECT_NE(glsl_from_golden(golden, changed, error), glsl_from_golden(golden, k_library, error));
}

TEST(GoldenGlsl, AFileThatIsNotThereIsAnError) {
    std::string error;
    EXPECT_FALSE(glsl_from_golden("// golden: glsl/library/gone.glsl\n", k_library, error));
    EXPECT_EQ(error, "the golden names glsl/library/gone.glsl, which is not there");
}

} // namespace
} // namespace hf::test
