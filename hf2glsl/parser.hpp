#pragma once
// Tokens -> syntax tree (GRAMMAR.md, "Program structure" and "Expressions").

#include <vector>

#include "hf2glsl/ast.hpp"
#include "hf2glsl/diagnostics.hpp"
#include "hf2glsl/token.hpp"

namespace hf {

/// Deepest nesting of parentheses, index brackets, unary operators, call arguments or if/while
/// blocks the parser accepts; deeper input is an error rather than a stack overflow.
inline constexpr int k_max_nesting = 256;

/// Tallest expression tree the parser accepts (a chain "1+1+...+1" of this many operators).
inline constexpr int k_max_expression_height = 4096;

/// Largest array a model may declare (GLSL keeps arrays in registers).
inline constexpr int k_max_array_length = 16384;

/// Parses a whole file. Errors go to `sink`; the parser recovers at statement and object
/// boundaries so one run reports several errors. The tree of a file with errors is incomplete
/// and must not be checked.
Program parse(const std::vector<Token>& tokens, DiagnosticSink& sink);

} // namespace hf
