#pragma once
// Syntax tree -> checked program: name resolution, call signatures, array lengths, the result
// rule, and which reads need a run-time "assigned" check.

#include <optional>
#include <string>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/diagnostics.hpp"

namespace hf {

/// Most object calls one evaluation of an object may make, the calls made by the objects it
/// calls included (a call inside a `while` loop counts once). Without a limit, N objects that
/// each call the one before twice take 2^N calls, on the CPU and in the inlined GLSL.
inline constexpr long long k_max_object_calls = 4096;

/// Deepest nesting of statements and expressions through object calls (a call adds the depth
/// of the object it calls), so that the evaluator's recursion stays far from the stack limit.
/// Object calls themselves nest at most k_max_nesting deep (each costs more stack).
inline constexpr int k_max_evaluation_depth = 8192;

/// Index of the object to compile: the one named `requested` (lower-cased) when not empty,
/// else `my_model`, else the first. Reports an unknown `requested` name to `sink`.
std::optional<int> choose_object(const Program& program, const std::string& requested,
                                 DiagnosticSink& sink);

/// Checks every object of `program` (annotating it in place) and fills `layouts`. Errors go to
/// `sink`; the result is usable only when none was reported.
std::vector<ObjectLayout> check(Program& program, DiagnosticSink& sink);

} // namespace hf
