#pragma once
// The form of the golden GLSL files (tests/golden/): the emitted text with each library file it
// holds (core.glsl, interval_core.glsl, the helpers a model pulls in, and the instances of
// templates with their placeholders filled, glsl/library/README.md) replaced by one line naming
// it, so that a golden holds the model's own code and the list of library pieces it uses, and
// the library's text stays once, in glsl/library/.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace hf::test {

/// Library files' texts by their names in glsl/library/ ("core.glsl").
using LibraryFiles = std::map<std::string, std::string>;

/// Every non-empty .glsl file of `folder`, by name; none when the folder cannot be read.
LibraryFiles read_library_files(const std::filesystem::path& folder);

/// `glsl` with each run of whole lines that is a library file's text (the longest file where
/// several fit) replaced by the line "// golden: glsl/library/<name>", followed, for a
/// template, by what each placeholder stands for (" HF_SUFFIX=_3_3 HF_LEN_0=3 HF_LEN_1=3").
std::string golden_from_glsl(const std::string& glsl, const LibraryFiles& library);

/// The complete GLSL that `golden` stands for: each "// golden: glsl/library/<name> ..." line
/// replaced by that file's text with its placeholders filled. Sets `error` and returns nothing
/// when a named file is not in `library` or a placeholder is not given.
std::optional<std::string> glsl_from_golden(const std::string& golden, const LibraryFiles& library,
                                            std::string& error);

} // namespace hf::test
