#pragma once
// Helpers of the GPU render tests: models compiled with their GLSL, style names.

#include <optional>
#include <ostream>
#include <string>

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"
#include "tests/render/image_diff.hpp"

namespace hf::render::test {

/// What every GPU-versus-CPU comparison accepts: at most 0.5% of the pixels more than 64 grey
/// levels apart. The shaders work in float, the reference in double, so a pixel right at a
/// threshold (silhouette, dither level, stroke edge) may fall on either side; a real difference
/// moves whole regions.
inline constexpr ImageTolerance k_gpu_cpu_tolerance{64, 0.005};

/// Compiles `source` with its GLSL (for both back ends). Returns nullopt and sets `error` to the
/// diagnostics when it does not compile.
inline std::optional<CompileResult> compile_source(const SourceFile& source, std::string& error) {
    CompileOptions options;
    // The GL driver compiles the GLSL anyway; glslang would only repeat that.
    options.validate_glsl = false;
    CompileResult result = compile(source, options);
    if (!result.ok) {
        error = format_diagnostics(source, result.diagnostics);
        return std::nullopt;
    }
    return result;
}

/// compile_source of the model file at `path`; nullopt and `error` also when it is missing.
inline std::optional<CompileResult> compile_model_file(const std::string& path,
                                                       std::string& error) {
    std::optional<SourceFile> source = read_source_file(path, error);
    if (!source) {
        return std::nullopt;
    }
    return compile_source(*source, error);
}

/// compile_model_file of models/<name>.hf.
inline std::optional<CompileResult> compile_project_model(const std::string& name,
                                                          std::string& error) {
    return compile_model_file(std::string(HFSKETCH_MODELS_DIR) + "/" + name + ".hf", error);
}

} // namespace hf::render::test

namespace hf::render {

/// Prints a style by name in gtest messages (found by argument-dependent lookup).
inline void PrintTo(Style style, std::ostream* out) { *out << style_name(style); }

} // namespace hf::render
