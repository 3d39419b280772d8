#pragma once
// Definite-assignment analysis: which reads can see a value that was never assigned in the
// current evaluation (GRAMMAR.md: that is a run-time error). Reads proven safe need no check;
// the others get Expr::needs_init_check and their slot is marked `tracked`.

#include "hf2glsl/ast.hpp"
#include "hf2glsl/checked_program.hpp"

namespace hf {

/// Annotates `object` (resolved by the checker) and marks tracked slots in `layout`.
/// Whole arrays passed to a function must be completely assigned.
void analyse_assignments(Object& object, ObjectLayout& layout);

} // namespace hf
