#pragma once
// The models the GPU evaluation test runs on, found on disk when the test starts.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "hf2glsl/compile.hpp"

namespace hf::test {

/// One model file and the object of it to compile.
struct ModelCase {
    /// Test name: folder tag and file stem, letters, digits and '_' only ("others_csg").
    std::string name;
    std::filesystem::path path;
    /// Object to compile; empty for the front end's default.
    std::string object;
};

/// Prints the case as its path (gtest shows it for a failing test).
inline void PrintTo(const ModelCase& model, std::ostream* out) { *out << model.path.string(); }

/// A model case compiled, with its parameters as the GPU gets them (floats; the CPU gets the
/// same floats as doubles).
struct CompiledCase {
    std::optional<SourceFile> source;
    CompileResult compiled;
    std::vector<float> params;
    /// Empty, or why the file could not be read or compiled (with the diagnostics).
    std::string error;
};

/// Reads and compiles `model` (with GLSL when `with_glsl`).
CompiledCase compile_case(const ModelCase& model, bool with_glsl);

/// Every *.hf file of every model folder, sorted by name within each folder. A missing folder
/// contributes nothing (expect_model_folders fails for it).
std::vector<ModelCase> all_model_cases();

/// The models a picture is made of: every *.hf file of HFSKETCH_MODELS_DIR and
/// HFSKETCH_OTHERS_MODELS_DIR (not the spec programs), sorted by name within each folder.
std::vector<ModelCase> render_model_cases();

/// The few models written by others that the OSMesa variant runs on; a missing file stays in
/// the list, so its test fails.
std::vector<ModelCase> osmesa_model_cases();

/// Fails the current test for each model folder that is missing or holds no *.hf file: every
/// test program made from the folders runs it as ModelFolders.exist.
void expect_model_folders();

} // namespace hf::test
