#pragma once
// What the CPU renderer evaluates the field on, decided once per render: the model's tape
// (lowered once here) or the tree, and with Evaluation::Automatic whichever evaluates the
// model's points faster.

#include <memory>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/tape/tape.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// The field of one render on the cpu.
struct CpuField {
    /// Tape or Tree.
    Evaluation evaluation = Evaluation::Tree;
    /// The model lowered at the render's parameters; set with Tape only.
    std::shared_ptr<const tape::Tape> tape;
};

/// options.evaluation resolved for `model` (a successful compile) at options.params: Tree as
/// it is; Tape with the lowered tape, or std::runtime_error (the lowering's reason in a
/// sentence) for a model without one; Automatic as choose_cpu_evaluation, lowering once.
/// Throws std::invalid_argument for Glsl.
CpuField prepare_cpu_field(const CompileResult& model, const RenderOptions& options);

/// Tape where the model lowers to a tape at options.params and its point evaluator is not
/// slower than the tree evaluator on 64 points of options.bbox (the best of three interleaved
/// rounds each); else Tree. The tape is 3 to 30 times faster on unions and blends of primitives
/// (and its per-tile tapes shorten the marching), 14 to 33 times slower where it unrolls a
/// distance primitive's Newton steps or SARDEF's bisections (docs/tape.md, "The CPU renderer on
/// the tape"). The choice is timed, so it can differ between runs where the two are close; the
/// pictures do not (the tape's values are the tree's, bit for bit).
Evaluation choose_cpu_evaluation(const CompileResult& model, const RenderOptions& options);

} // namespace hf::render
