#pragma once
// Per-box pruning (docs/tape.md "Simplification over a box"): a shorter tape that has the
// original's sign over one box, from the original's interval evaluation there.
//
// Contract, for every point p of the box: original(p) >= 0 and not failed <=> simplified(p) >= 0
// and not failed (up to the R-functions' rounding at underflow and overflow, docs/tape.md), so an
// interval evaluation of the simplified tape over any sub-box proves no wrong sign. Only the
// sign: the simplified field's value is not the original's (normals, colours and attributes come
// from the original tape; the result has no attributes).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// Simplifies one tape over boxes, reusing its buffers: give each thread its own.
class Simplifier {
  public:
    /// `tape` must outlive the simplifier.
    explicit Simplifier(const Tape& tape);

    /// The tape simplified over the box [lo, hi] (lo <= hi on each axis): valid until the next
    /// call. Instructions whose error may count in the box stay, with what they read; the
    /// others only where the field's sign needs them, renumbered in their order (SSA); the
    /// constants -1 and 1 that replace decided parts come first.
    const Tape& simplify(const glm::dvec3& lo, const glm::dvec3& hi);

    /// Instructions of the original tape that the last result kept (its constants -1 and 1
    /// not counted).
    std::size_t kept() const { return kept_; }

    /// The interval evaluation of the original tape over the last box.
    const IntervalEvaluator& evaluator() const { return evaluator_; }

  private:
    /// How the registers' users read them; Sign: only the sign counts, >= 0 against < 0;
    /// SignPositive: only > 0 against <= 0 (the subtrahend of a sign).
    enum class Use : std::uint8_t { None, Sign, SignPositive, Value };

    void use(std::uint32_t r, Use how);
    /// Decides register i (its users' rules are decided): what its users read instead, and
    /// how it reads its operands when it stays.
    void decide(std::uint32_t i);
    /// The hints whose result stays itself and whose operands stay with their values,
    /// renumbered, into the result.
    void keep_hints();

    const Tape& tape_;
    IntervalEvaluator evaluator_;
    std::vector<Use> uses_;
    /// The register that replaces each one (itself when it stays), or k_minus_one / k_plus_one.
    std::vector<std::uint32_t> replacement_;
    std::vector<char> stays_;
    std::vector<std::uint32_t> renumbered_;
    /// A register with a use was replaced by -1 (by 1): the result starts with that constant.
    bool minus_one_ = false;
    bool plus_one_ = false;
    Tape result_;
    std::size_t kept_ = 0;
};

/// The tape simplified over the box [lo, hi] (Simplifier::simplify, once).
Tape simplify(const Tape& tape, const glm::dvec3& lo, const glm::dvec3& hi);

} // namespace hf::tape
