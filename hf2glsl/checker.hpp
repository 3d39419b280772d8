#pragma once
// Syntax tree -> checked program: name resolution, call signatures, array lengths, the result
// rule, and which reads need a run-time "assigned" check.

#include <optional>
#include <string>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/diagnostics.hpp"

namespace hf {

/// Index of the object to compile: the one named `requested` (lower-cased) when not empty,
/// else `my_model`, else the first. Reports an unknown `requested` name to `sink`.
std::optional<int> choose_object(const Program& program, const std::string& requested,
                                 DiagnosticSink& sink);

/// Checks every object of `program` (annotating it in place) and fills `layouts`. Errors go to
/// `sink`; the result is usable only when none was reported.
std::vector<ObjectLayout> check(Program& program, DiagnosticSink& sink);

} // namespace hf
