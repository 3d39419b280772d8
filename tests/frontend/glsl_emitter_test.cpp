// The GLSL back end: every model compiles to GLSL that glslang accepts, deterministically.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "tests/data_files.hpp"
#include "tests/frontend/golden_glsl.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> all_model_files() {
    std::vector<std::string> files;
    for (const char* folder : {HFSKETCH_MODELS_DIR, HFSKETCH_OTHERS_MODELS_DIR}) {
        for (const fs::path& file : test::data_files(folder, ".hf")) {
            files.push_back(file.string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string test_name(const std::string& path) {
    const bool ours = fs::path(path).parent_path() == fs::path(HFSKETCH_MODELS_DIR);
    std::string name = (ours ? "project_" : "others_") + fs::path(path).stem().string();
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
            c = '_';
        }
    }
    return name;
}

class EveryModel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryModel, CompilesToValidGlsl) {
    std::string error;
    const auto source = read_source_file(GetParam(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options; // validate_glsl is on: glslang must accept the output
    if (GetParam().find("paulbourke_HF_prog_CSGobj") != std::string::npos) {
        options.object = "csgobj";
    }
    const CompileResult first = compile(*source, options);
    ASSERT_TRUE(first.ok) << format_diagnostics(*source, first.diagnostics);
    EXPECT_NE(first.glsl.find("float hf_model(vec3 p)"), std::string::npos);
    EXPECT_NE(first.glsl.find("uniform float u_a[" + std::to_string(first.info.param_count) + "]"),
              std::string::npos);
    const CompileResult second = compile(*source, options);
    EXPECT_EQ(first.glsl, second.glsl) << "the emitter must be deterministic";
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, ::testing::ValuesIn(all_model_files()),
                         [](const auto& test_info) { return test_name(test_info.param); });

// Golden GLSL: the emitted text of every model is kept in tests/golden/ so that a change to the
// emitter or the library shows up as a reviewable diff. A golden holds the model's own code and
// a line per library piece the text holds (a file of glsl/library/, or a template's instance
// with what its placeholders stand for; golden_glsl.hpp); the test compares the whole emitted
// text with the golden and those files.
// HFSKETCH_UPDATE_GOLDEN=1 rewrites them (scripts/update_golden.sh); a missing golden file is a
// failure.
TEST_P(EveryModel, MatchesGoldenGlsl) {
    std::string error;
    const auto source = read_source_file(GetParam(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.validate_glsl = false;
    if (GetParam().find("paulbourke_HF_prog_CSGobj") != std::string::npos) {
        options.object = "csgobj";
    }
    SourceFile named = *source;
    named.name = fs::path(GetParam()).filename().string(); // no machine paths in the goldens
    const CompileResult result = compile(named, options);
    ASSERT_TRUE(result.ok);
    const test::LibraryFiles library = test::read_library_files(HFSKETCH_GLSL_LIBRARY_DIR);
    ASSERT_FALSE(library.empty()) << "no library files in " << HFSKETCH_GLSL_LIBRARY_DIR;
    const fs::path golden = fs::path(HFSKETCH_GOLDEN_DIR) / (test_name(GetParam()) + ".glsl");
    const char* update = std::getenv("HFSKETCH_UPDATE_GOLDEN");
    if (update != nullptr && std::string(update) == "1") {
        std::ofstream(golden, std::ios::binary) << test::golden_from_glsl(result.glsl, library);
        return;
    }
    std::ifstream file(golden, std::ios::binary);
    ASSERT_TRUE(file) << "missing golden file " << golden
                      << " (run scripts/update_golden.sh and review the diff)";
    std::ostringstream text;
    text << file.rdbuf();
    const std::optional<std::string> expected = test::glsl_from_golden(text.str(), library, error);
    ASSERT_TRUE(expected) << golden << ": " << error;
    EXPECT_EQ(result.glsl, *expected)
        << "the GLSL of " << GetParam() << " changed; if that is intended, run "
        << "scripts/update_golden.sh and review the diff";
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EveryModel);

TEST(GlslEmitter, ModelFoldersAreNotEmpty) {
    test::expect_data_folder(HFSKETCH_MODELS_DIR, ".hf", "the project's models");
    test::expect_data_folder(HFSKETCH_OTHERS_MODELS_DIR, ".hf", "the models written by others");
    EXPECT_GE(all_model_files().size(), 14u);
}

TEST(GlslEmitter, NamesThatCollideWithGlslAreMangled) {
    const std::string text =
        "main(x[3], a[1]) { float = 1; vec3 = 2; discard = 3; texture = 4; gl_position = 5;\n"
        "uniform = 6; p = 7; hf_model = 8; a__b = 9; main = float + vec3 + discard + texture +\n"
        "gl_position + uniform + p + hf_model + a__b; }\n";
    const CompileResult result = compile(SourceFile{"names.hf", text}, CompileOptions{});
    ASSERT_TRUE(result.ok) << format_diagnostics(SourceFile{"names.hf", text}, result.diagnostics);
    EXPECT_NE(result.glsl.find("float hf_o_main("), std::string::npos);
    EXPECT_NE(result.glsl.find("w_a_0_0b"), std::string::npos);
}

// llvmpipe keeps local arrays in memory of every lane: an array that only lists at the top
// level write is a GLSL constant per list (tests/spec/valid/arrays_given_by_lists.hf checks the
// values on the CPU and the GPU).
TEST(GlslEmitter, ArraysGivenOnlyByListsAreConstants) {
    const std::string text = "m(x[3], a[1]) { array c[2], d[2], e[2];\n"
                             "c = [1, 2]; f = c[1]; c = [3, 4]; g = c[2];\n"
                             "d = [5, 6]; d[1] = x[1];\n"
                             "if x[2] > 0 then e = [7, 8]; else e = [9, 10]; endif;\n"
                             "m = f + g + d[1] + e[1]; }\n";
    const CompileResult result = compile(SourceFile{"lists.hf", text}, CompileOptions{});
    ASSERT_TRUE(result.ok) << format_diagnostics(SourceFile{"lists.hf", text}, result.diagnostics);
    EXPECT_NE(result.glsl.find("const float k0_c[2] = float[2](1.0, 2.0);"), std::string::npos);
    EXPECT_NE(result.glsl.find("const float k1_c[2] = float[2](3.0, 4.0);"), std::string::npos);
    EXPECT_NE(result.glsl.find("v_f = k0_c[0];"), std::string::npos);
    EXPECT_NE(result.glsl.find("v_g = k1_c[1];"), std::string::npos);
    EXPECT_NE(result.glsl.find("const vec2 k1_c[2] = vec2[2](vec2(3.0), vec2(4.0));"),
              std::string::npos);
    // An element assignment, lists in branches: variables.
    EXPECT_NE(result.glsl.find("float v_d[2];"), std::string::npos);
    EXPECT_NE(result.glsl.find("float v_e[2];"), std::string::npos);
    EXPECT_EQ(result.glsl.find("k0_d"), std::string::npos);
    EXPECT_EQ(result.glsl.find("k0_e"), std::string::npos);
}

} // namespace
} // namespace hf
