#pragma once
// Which operations of the tape are section 1 built-ins: every evaluator calls that row's own
// forms (`cpu` at points, `interval` over boxes), so a tape computes what the tree evaluator
// does.

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// The built-in row that computes `op` (sqrt, min, atan2, ...), nullptr for the operations the
/// evaluators compute themselves (arithmetic, R-functions, comparisons, select, ...).
const Builtin* builtin_of(Op op);

} // namespace hf::tape
