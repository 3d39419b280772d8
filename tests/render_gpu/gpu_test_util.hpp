#pragma once
// Helpers of the GPU render tests: models compiled with their GLSL, style names.

#include <optional>
#include <ostream>
#include <string>

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"

namespace hf::render::test {

/// Compiles models/<name>.hf with its GLSL (for both back ends). Returns nullopt and sets
/// `error` when the file is missing or does not compile.
inline std::optional<CompileResult> compile_project_model(const std::string& name,
                                                          std::string& error) {
    const std::string path = std::string(HFSKETCH_MODELS_DIR) + "/" + name + ".hf";
    std::optional<SourceFile> source = read_source_file(path, error);
    if (!source) {
        return std::nullopt;
    }
    CompileOptions options;
    // The GL driver compiles the GLSL anyway; glslang would only repeat that.
    options.validate_glsl = false;
    CompileResult result = compile(*source, options);
    if (!result.ok) {
        error = format_diagnostics(*source, result.diagnostics);
        return std::nullopt;
    }
    return result;
}

/// The --style name of `style`, for test names.
inline const char* style_name(Style style) {
    switch (style) {
    case Style::Shaded:
        return "shaded";
    case Style::Silhouette:
        return "silhouette";
    case Style::Dither8:
        return "dither8";
    case Style::Dither4:
        return "dither4";
    case Style::Random:
        return "random";
    case Style::Strokes:
        return "strokes";
    }
    return "unknown";
}

} // namespace hf::render::test

namespace hf::render {

/// Prints a style by name in gtest messages (found by argument-dependent lookup).
inline void PrintTo(Style style, std::ostream* out) { *out << test::style_name(style); }

} // namespace hf::render
