#pragma once
// A tape's bounds over an axis-aligned box (docs/tape.md "Interval evaluation"), with the
// contract of hf::Evaluator::interval (docs/interval.md "Guarantee"), and what the per-box
// pruning (simplify.hpp) reads of every register.
//
// A register *has a value* at a point where its instruction does not hit its run-time error
// (whatever its guard) and the registers it reads have values there (a Select: its condition and
// the operand it takes). The bounds of a register hold its value at every point of the box where
// it has one. That gives the field's guarantee under the lowering's guard invariant: where a
// register has no value, nothing that counts reads it (it reaches the field only through a Select
// that does not take it there, and an instruction whose error counts reads it only where its
// guard is false): guards are the path conditions of the branches.

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/interval.hpp"
#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// What an interval evaluation knows of one register over the box.
struct RegisterBounds {
    /// Holds the register's value at every point of the box where it has one; unknown
    /// (-inf, inf) when nothing is known, (-inf, -inf) when `no_value`.
    Interval value = k_unknown_interval;
    /// The instruction can fail and its run-time error is possible at some point of the box
    /// (whatever its guard).
    bool may_err = false;
    /// `may_err` and the guard is not surely false: its failure may count (the pruning keeps
    /// the instruction).
    bool may_fail = false;
    /// Every point of the box fails: the guard is surely true and the error hits every point
    /// where the operands have values (the others fail where those are computed).
    bool surely_fails = false;
    /// No point of the box gives the register a value.
    bool no_value = false;
};

/// Evaluates one tape over boxes. Keeps a register file: give each thread its own.
class IntervalEvaluator {
  public:
    /// `tape` must outlive the evaluator.
    explicit IntervalEvaluator(const Tape& tape);

    /// Bounds of the field over the box [lo, hi] (lo <= hi on each axis): every value of a point
    /// of the box where the evaluation does not fail lies within. (-inf, -inf) when every point
    /// fails, unknown (-inf, inf) when nothing is known.
    Interval interval(const glm::dvec3& lo, const glm::dvec3& hi);

    /// Every register after the last interval() call.
    std::span<const RegisterBounds> registers() const { return registers_; }

    /// True when the last interval() call proved that every point of its box fails.
    bool all_failed() const { return all_failed_; }

  private:
    /// What the evaluation needs of each instruction's row of the operation tables.
    struct Step {
        const Builtin* builtin;
        std::uint8_t operands;
        bool can_fail;
    };

    /// Narrows register i by the tape's hints for it (docs/tape.md "Interval hints"); called
    /// once per register, in order.
    void apply_hints(std::uint32_t i);

    const Tape& tape_;
    std::vector<Step> steps_;
    std::vector<RegisterBounds> registers_;
    bool all_failed_ = false;
    /// The first hint of a register not yet reached.
    std::size_t next_hint_ = 0;
    /// A hint's operand bounds and arguments (buffers).
    std::vector<Interval> hint_values_;
    std::vector<IntervalArg> hint_args_;
};

/// Truth of a guard register over the box (iv::truth: 1, 0 or -1); k_none is always true, a
/// guard without a value undecided.
int guard_truth(std::span<const RegisterBounds> registers, std::uint32_t guard);

} // namespace hf::tape
