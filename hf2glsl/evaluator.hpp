#pragma once
// The CPU back end: the value of the compiled object at a point, with the reference
// interpreter's run-time rules (hf2glsl/runtime.hpp).

#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/interval.hpp"
#include "hf2glsl/runtime.hpp"

namespace hf {

struct CheckedProgram;
class EvaluatorFrames;
class IntervalFrames;
class TapeBackend;
namespace tape {
struct Tape;
}

/// Evaluates one checked program. Not thread-safe: give each thread its own Evaluator (they are
/// cheap to copy-construct from the same program).
class Evaluator {
  public:
    /// `params` are the values of a[1], a[2], ...; missing ones are 0, extra ones ignored.
    Evaluator(std::shared_ptr<const CheckedProgram> program, std::vector<double> params);
    ~Evaluator();
    Evaluator(const Evaluator& other);
    Evaluator& operator=(const Evaluator&) = delete;

    /// f at `p`; NaN when the evaluation fails (`last_error()` then says why).
    double value(const glm::dvec3& p);

    /// value() at each of `points` into `out` (as long), counted as that many value() calls;
    /// on the tape in passes of up to tape::PointEvaluator::k_batch points. attributes() and
    /// last_error() are left unspecified.
    void values(std::span<const glm::dvec3> points, std::span<double> out);

    /// Central-difference gradient: (f(p + h e_i) - f(p - h e_i)) / 2h per axis. NaN components
    /// when an evaluation fails.
    glm::dvec3 gradient(const glm::dvec3& p, double h = 1e-5);

    /// s[1], s[2], ... of the object after the last call of value() (gradient() calls it six
    /// times: its last one), zeroed before each call as the reference's s; after a failed
    /// evaluation, what was written before the failure. Empty when the object's header has no
    /// s (docs/semantics-attributes.md). Valid until the next call of value() or gradient().
    std::span<const double> attributes() const;

    /// Message of the last failed evaluation (static text), nullptr when it succeeded.
    const char* last_error() const { return last_error_; }

    /// Bounds of f over the box [box_min, box_max] (componentwise box_min <= box_max): for
    /// every point p of the box where value(p) is not NaN, lo <= value(p) <= hi. {-inf, +inf}
    /// when nothing is known (docs/interval.md says when that happens).
    Interval interval(const glm::dvec3& box_min, const glm::dvec3& box_max);

    /// From now on value(), gradient(), attributes() and interval() evaluate `tape`, the
    /// program lowered at this evaluator's parameters (tape::lower), instead of walking the
    /// tree: the same values and failures (docs/tape.md, "Lowering"), a few times faster; the
    /// intervals are the tape's (docs/tape.md, "Interval evaluation"). Copies share the tape.
    void use_tape(std::shared_ptr<const tape::Tape> tape);

    /// The tape use_tape() gave; nullptr while the tree is walked.
    const tape::Tape* tape() const;

    /// Makes sign_value() and sign_interval() evaluate `shorter` instead of the whole field: a
    /// tape with the field's sign at every point of a box (tape::Simplifier), in which the
    /// caller then evaluates them. `shorter` must outlive this evaluator or an unfocus() call.
    /// Needs use_tape() first; a copy is not focused.
    void focus(const tape::Tape& shorter);

    /// sign_value() and sign_interval() evaluate the whole field again.
    void unfocus();

    /// value(p), or while focused the value of the focused tape, which has the field's sign
    /// (>= 0 and not failed, or not) but not its value. Counted as value() is.
    double sign_value(const glm::dvec3& p);

    /// interval(), or while focused the bounds of the focused tape over the box: its bounds
    /// decide the field's sign where they exclude 0. Counted as interval() is.
    Interval sign_interval(const glm::dvec3& box_min, const glm::dvec3& box_max);

    /// Number of calls of value() so far (gradient() counts its six); interval() calls are
    /// not counted here but in interval_count().
    long long evaluation_count() const { return evaluations_; }

    /// Number of calls of interval() so far.
    long long interval_count() const { return intervals_; }

  private:
    std::shared_ptr<const CheckedProgram> program_;
    std::vector<double> params_;
    std::unique_ptr<EvaluatorFrames> frames_;
    std::unique_ptr<IntervalFrames> interval_frames_;
    std::unique_ptr<TapeBackend> tape_;
    const char* last_error_ = nullptr;
    long long evaluations_ = 0;
    long long intervals_ = 0;
};

} // namespace hf
