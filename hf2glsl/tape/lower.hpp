#pragma once
// A checked program lowered to a tape (docs/tape.md, "Lowering"): the main object at given
// parameter values, with the tree evaluator's values and run-time errors.

#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hf2glsl/tape/tape.hpp"

namespace hf {
struct CheckedProgram;
struct Expr;
} // namespace hf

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

/// (a built-in call, the index of one of its whole-array arguments).
using CallArgument = std::pair<const Expr*, std::size_t>;

/// The whole-array arguments, not written by the call, that hold the same finite constants,
/// every element assigned, at every evaluation of their call for any point and any a[] (the
/// legs of models/ant.hf, filled by a loop over constants): the GLSL emitter passes them as
/// GLSL constants, so the code that fills them is dead there. Found by lowering with a[]
/// unknown; empty when that fails (a loop on a[] or on the point, more instructions than a
/// tape holds).
std::map<CallArgument, std::vector<double>> constant_array_arguments(const CheckedProgram& program);

} // namespace hf::tape
