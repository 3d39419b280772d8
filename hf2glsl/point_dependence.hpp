#pragma once
// Which values of an object may differ from point to point (docs/interval.md, "Branching
// library functions"): the interval form joins both branches of an `if` only where its condition
// may, and keeps the plain test (decided for every box) where it depends on constants and the
// parameters a alone, so that those `if`s cost no code.

#include <vector>

#include "hf2glsl/checked_program.hpp"

namespace hf {

/// The variables of one object that may depend on the point, conservatively: x and s, what an
/// object call returns, what is computed from those, what a built-in writes into an array when
/// one of its arguments depends on the point, and whatever is assigned under a condition or in a
/// loop that does (flow-insensitive: a variable is dependent everywhere if anywhere).
class PointDependence {
  public:
    PointDependence(const Object& object, const ObjectLayout& layout);

    /// Whether `expr` may differ from point to point.
    bool depends(const Expr& expr) const;

  private:
    bool mark(const std::vector<StmtPtr>& body, bool under_dependent);
    bool mark_writes(const Expr& expr);
    bool set(std::vector<char>& flags, int slot);

    std::vector<char> scalars_;
    std::vector<char> arrays_;
};

} // namespace hf
