#pragma once
// A GL driver's shader info log read back to the model: the messages about lines of the
// model's GLSL (source string 0 of the trace pass) become diagnostics at the model's
// statements, through CompileResult::glsl_line_offsets.

#include <optional>
#include <string>
#include <string_view>

#include "hf2glsl/compile.hpp"

namespace hf::render {

/// One message of an info log that names a place.
struct DriverLogEntry {
    int source_string = 0;
    /// 1-based line within the source string (each part of a stage starts at "#line 1 <k>").
    int line = 0;
    bool error = false;
    /// The message after the place and the "error:" / "warning:" word.
    std::string message;
};

/// Parses one line of an info log in the forms drivers use: Mesa "0:12(5): error: MSG",
/// NVIDIA "0(12) : error C0000: MSG", AMD and glslang "ERROR: 0:12: MSG" (and WARNING:).
/// nullopt for any other line.
std::optional<DriverLogEntry> parse_driver_log_line(std::string_view line);

/// The errors of `log` about lines of source string `model_string` that came from the model
/// (`model.glsl_line_offsets`), as the front end prints diagnostics ("file:line:col: error: the
/// GL driver rejected the GLSL made from here: MSG", the source line, a caret), in log order
/// without repeats. Empty when no error of the log points into the model.
std::string map_driver_log(std::string_view log, int model_string, const CompileResult& model);

} // namespace hf::render
