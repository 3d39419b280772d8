#pragma once
// What an hf::Evaluator evaluates when it runs on the program's tape (Evaluator::use_tape): the
// tape's point and interval evaluators, and the shorter tape of the box the caller works in.

#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/interval.hpp"
#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "hf2glsl/tape/tape.hpp"

namespace hf {

/// The evaluators of one tape and of the tape the caller focused on. Not thread-safe.
class TapeBackend {
  public:
    explicit TapeBackend(std::shared_ptr<const tape::Tape> tape);

    /// The whole tape's value at `p` (NaN on failure, `error` then says why).
    double value(const glm::dvec3& p, const char*& error);
    /// The whole tape's values at `points` into `out` (PointEvaluator::values, in batches).
    void values(std::span<const glm::dvec3> points, std::span<double> out);
    std::span<const double> attributes() const { return points_.attributes(); }
    Interval interval(const glm::dvec3& lo, const glm::dvec3& hi);

    /// sign_value() and sign_interval() evaluate `shorter` until the next focus() or
    /// unfocus(); `shorter` must outlive this backend or an unfocus() call.
    void focus(const tape::Tape& shorter);
    /// Back to the whole tape; forgets the evaluators of the tapes focused on.
    void unfocus();
    double sign_value(const glm::dvec3& p);
    Interval sign_interval(const glm::dvec3& lo, const glm::dvec3& hi);

    const std::shared_ptr<const tape::Tape>& tape() const { return whole_; }

  private:
    /// The evaluators of one focused tape.
    struct Focused {
        explicit Focused(const tape::Tape& t) : tape(&t), points(t), boxes(t) {}
        const tape::Tape* tape;
        tape::PointEvaluator points;
        tape::IntervalEvaluator boxes;
    };
    /// Tapes whose evaluators are kept for the next focus on them: a row of pixels crosses a
    /// tile every 16 pixels, and the next row the same tiles again.
    static constexpr std::size_t k_kept_focuses = 96;

    std::shared_ptr<const tape::Tape> whole_;
    tape::PointEvaluator points_;
    tape::IntervalEvaluator boxes_;
    /// The focused tape's evaluators; nullptr: the whole tape's.
    Focused* focused_ = nullptr;
    std::vector<std::unique_ptr<Focused>> kept_;
    /// Where the next tape not kept replaces one (round robin).
    std::size_t next_replaced_ = 0;
};

} // namespace hf
