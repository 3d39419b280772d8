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

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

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

/// The registers of an interval evaluation, as the evaluator keeps them: the bounds in one
/// array, the four flags of RegisterBounds as bits of another. Valid until the evaluator's next
/// interval() call.
class RegisterFile {
  public:
    /// Bits of flags().
    static constexpr std::uint8_t k_no_value = 1;
    static constexpr std::uint8_t k_may_err = 2;
    static constexpr std::uint8_t k_may_fail = 4;
    static constexpr std::uint8_t k_surely_fails = 8;

    RegisterFile(const Interval* values, const std::uint8_t* flags, std::size_t size)
        : values_(values), flags_(flags), size_(size) {}

    /// Register i (i < size()).
    RegisterBounds operator[](std::size_t i) const {
        const std::uint8_t f = flags_[i];
        return {values_[i], (f & k_may_err) != 0, (f & k_may_fail) != 0, (f & k_surely_fails) != 0,
                (f & k_no_value) != 0};
    }
    /// The number of registers (the tape's instructions).
    std::size_t size() const { return size_; }
    /// RegisterBounds::value of register i.
    Interval value(std::size_t i) const { return values_[i]; }
    /// The flags of register i (k_no_value ...).
    std::uint8_t flags(std::size_t i) const { return flags_[i]; }
    bool no_value(std::size_t i) const { return (flags_[i] & k_no_value) != 0; }
    bool may_err(std::size_t i) const { return (flags_[i] & k_may_err) != 0; }
    bool may_fail(std::size_t i) const { return (flags_[i] & k_may_fail) != 0; }

  private:
    const Interval* values_;
    const std::uint8_t* flags_;
    std::size_t size_;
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
    RegisterFile registers() const {
        return RegisterFile(values_.data(), flags_.data(), tape_.instructions.size());
    }

    /// True when the last interval() call proved that every point of its box fails.
    bool all_failed() const { return all_failed_; }

  private:
    /// One instruction that is not a constant (the constants' registers are set once): its
    /// register, its operands (a missing one is the register holding 0) and guard (missing:
    /// the register holding 1).
    struct Step {
        std::uint32_t out;
        std::uint32_t a;
        std::uint32_t b;
        std::uint32_t c;
        std::uint32_t guard;
        Op op;
        bool can_fail;
        /// The first of the tape's hints for `out` (docs/tape.md "Interval hints"); k_none
        /// when it has none.
        std::uint32_t hint;
    };

    /// Orders the steps by depth and operation (interval_evaluator.cpp).
    void schedule_by_operation();

    /// Narrows step s's register by the tape's hints for it; after the registers the hints
    /// read (the scheduling keeps them before s).
    void apply_hints(const Step& s);

    const Tape& tape_;
    std::vector<Step> steps_;
    /// A register each, then [0, 0] and [1, 1] (the missing operands and guards).
    std::vector<Interval> values_;
    std::vector<std::uint8_t> flags_;
    bool all_failed_ = false;
    /// A hint's operand bounds and arguments (buffers).
    std::vector<Interval> hint_values_;
    std::vector<IntervalArg> hint_args_;
};

/// Truth of a guard register over the box (iv::truth: 1, 0 or -1); k_none is always true, a
/// guard without a value undecided.
int guard_truth(const RegisterFile& registers, std::uint32_t guard);

} // namespace hf::tape
