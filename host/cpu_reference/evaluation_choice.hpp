#pragma once
// Which evaluator the CPU renderer runs a model on when the options leave it open
// (Evaluation::Automatic): the tape or the tree, whichever evaluates the model's points faster.

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Tape where the model lowers to a tape at options.params and its point evaluator is not
/// slower than the tree evaluator on 64 points of options.bbox (the best of three interleaved
/// rounds each); else Tree. The tape is 3 to 30 times faster on unions and blends of primitives
/// (and its per-tile tapes shorten the marching), 14 to 33 times slower where it unrolls a
/// distance primitive's Newton steps or SARDEF's bisections (docs/tape.md, "The CPU renderer on
/// the tape"). The choice is timed, so it can differ between runs where the two are close; the
/// pictures do not (the tape's values are the tree's, bit for bit).
Evaluation choose_cpu_evaluation(const CompileResult& model, const RenderOptions& options);

} // namespace hf::render
