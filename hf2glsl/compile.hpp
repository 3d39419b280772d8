#pragma once
// The front end's one entry point: HyperFun source in, checked program and GLSL out.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hf2glsl/diagnostics.hpp"
#include "hf2glsl/model_info.hpp"

namespace hf {

struct CheckedProgram;

/// Options of one compilation.
struct CompileOptions {
    /// Object to compile; empty: the one named `my_model`, else the first in the file.
    std::string object;
    /// Validate the generated GLSL with glslang (an internal error is reported when it fails).
    bool validate_glsl = true;
    /// Produce GLSL at all (the CPU evaluator alone does not need it).
    bool emit_glsl = true;
};

/// What a compilation produced. `ok` is false when any error was reported; `program` and `glsl`
/// are then empty.
struct CompileResult {
    bool ok = false;
    std::vector<Diagnostic> diagnostics;
    /// The checked program, for the CPU evaluator (shared: evaluators keep it alive).
    std::shared_ptr<const CheckedProgram> program;
    /// Self-contained GLSL 4.50 text (no #version line) defining `float hf_model(vec3 p)`,
    /// `vec2 hf_model_interval(vec3 box_min, vec3 box_max)` (docs/interval.md) and
    /// `uniform float u_a[N]` with N = `info.param_count`.
    std::string glsl;
    /// Per line of `glsl` (index 0 is line 1): the byte offset in the source of the statement
    /// or object header it was made from, or k_no_source_offset (glsl_emitter.hpp) for library
    /// code. A GL driver's complaint about a line of `glsl` can so be reported at the model.
    std::vector<std::size_t> glsl_line_offsets;
    /// The chosen object and the model's metadata comments.
    ModelInfo info;
};

/// Lex, parse, check and (optionally) emit GLSL for `source`.
CompileResult compile(const SourceFile& source, const CompileOptions& options);

/// The glslang check that compile() makes with CompileOptions::validate_glsl, for a result
/// compiled without it (whose GLSL turns out to be needed): on failure the internal error is
/// added to result.diagnostics, result.ok becomes false and false is returned.
bool validate_compiled_glsl(CompileResult& result);

/// Reads a model file; on failure returns nullopt and sets `error` to a plain sentence.
std::optional<SourceFile> read_source_file(const std::string& path, std::string& error);

} // namespace hf
