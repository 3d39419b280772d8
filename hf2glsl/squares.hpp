#pragma once
// Finds the products x * x whose interval is a square (docs/interval.md): a checked-program pass.

#include "hf2glsl/ast.hpp"

namespace hf {

/// Sets Expr::is_square on every Multiply whose two operands are the same expression (the same
/// names, elements, numbers, operators and built-in calls) that writes nothing: no object call,
/// no call of a built-in that writes into an array. Both sides then have the same value at every
/// point, so an interval back end may evaluate one side and square it.
void mark_squares(Program& program);

} // namespace hf
