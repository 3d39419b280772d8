#pragma once
// Builds a tape instruction by instruction: constants fold (by hf::tape::apply, so folded values
// are the point evaluator's), identical instructions are shared (hash-consing), and finish()
// drops what no output and no possible run-time error needs (docs/tape.md, "Lowering").

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// A register of the tape being built.
using Reg = std::uint32_t;

/// Most instructions a lowering may emit before it gives up (unrolled loops can be long).
inline constexpr std::size_t k_max_instructions = 1u << 20;

/// The tape under construction and the path it is on: the guard (path condition) that new
/// run-time errors get, and whether the path has already failed for every point it is taken at.
class TapeBuilder {
  public:
    TapeBuilder();

    /// A Constant register (one per distinct bit pattern).
    Reg constant(double value);
    /// `op` on the operands, folded when they are all constants. An op that can fail gets the
    /// current guard; one that fails on constants fails the current path (dead()).
    Reg emit(Op op, Reg a = k_none, Reg b = k_none, Reg c = k_none);
    /// `op` whose run-time error never counts: the CPU code calls the plain C++ function there
    /// (a division by a value known to be >= EPS in magnitude, a root of a sum of squares).
    Reg emit_unchecked(Op op, Reg a, Reg b = k_none);
    /// Fails the current path (a constant index out of range, the loop budget).
    void fail();
    /// Records an interval hint (its operands registers of this builder, constants inline).
    void hint(IntervalHint hint) { hints_.push_back(std::move(hint)); }

    bool is_constant(Reg r) const { return instructions_[r].op == Op::Constant; }
    /// The value of a Constant register.
    double value(Reg r) const { return instructions_[r].constant; }

    /// The path condition new run-time errors get (k_none at the top level).
    Reg guard() const { return guard_; }
    void set_guard(Reg guard) { guard_ = guard; }
    /// The current path fails wherever it is taken: nothing more is emitted on it.
    bool dead() const { return dead_; }
    void set_dead(bool dead) { dead_ = dead; }
    /// More than k_max_instructions were emitted.
    bool overflowed() const { return instructions_.size() > k_max_instructions; }

    /// The tape with these outputs, without the instructions that neither an output nor a
    /// run-time error that can still happen needs, renumbered in order; with the hints whose
    /// registers all stay.
    Tape finish(Reg field, const std::vector<Reg>& attributes) const;

  private:
    struct Key {
        Op op;
        Reg a, b, c, guard;
        std::uint64_t bits;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };

    Reg add(const Instruction& in);
    Reg fold(Op op, Reg a, Reg b, Reg c, Reg guard);

    std::vector<Instruction> instructions_;
    std::vector<IntervalHint> hints_;
    std::unordered_map<Key, Reg, KeyHash> index_;
    Reg guard_ = k_none;
    bool dead_ = false;
    Reg never_ = k_none;
};

} // namespace hf::tape
