#pragma once
// A checked program lowered to a tape (docs/tape.md, "Lowering"): the main object at given
// parameter values, with the tree evaluator's values and run-time errors.

#include <optional>
#include <span>
#include <string>

#include "hf2glsl/tape/tape.hpp"

namespace hf {
struct CheckedProgram;
}

namespace hf::tape {

/// A tape, or why the program has none.
struct LowerResult {
    /// The main object's tape; absent when the program cannot be expressed as one.
    std::optional<Tape> tape;
    /// Without a tape: a plain sentence naming the cause and its line ("a while loop whose
    /// condition depends on the point (line 12)", "hfConvMesh has no tape form yet").
    std::string reason;
};

/// Lowers the main object of `program` with a[1], a[2], ... = `params` (missing ones 0) as
/// constants. PointEvaluator on the tape gives Evaluator::value's numbers and failures; a[]
/// changes need a new lowering.
LowerResult lower(const CheckedProgram& program, std::span<const double> params);

} // namespace hf::tape
