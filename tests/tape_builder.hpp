#pragma once
// Hand-built tapes for the tape tests: one call an instruction, registers as returned.

#include <cmath>
#include <cstdint>
#include <vector>

#include "hf2glsl/tape/tape.hpp"

namespace hf::test {

/// Appends instructions to a tape; each call returns the new register.
class TapeBuilder {
  public:
    /// `op` of `a`, `b`, `c`, whose error counts only where `guard` is true.
    std::uint32_t op(tape::Op op, std::uint32_t a = tape::k_none, std::uint32_t b = tape::k_none,
                     std::uint32_t c = tape::k_none, std::uint32_t guard = tape::k_none) {
        tape_.instructions.push_back({op, a, b, c, guard, 0.0});
        return static_cast<std::uint32_t>(tape_.instructions.size() - 1);
    }
    std::uint32_t constant(double value) {
        tape_.instructions.push_back(
            {tape::Op::Constant, tape::k_none, tape::k_none, tape::k_none, tape::k_none, value});
        return static_cast<std::uint32_t>(tape_.instructions.size() - 1);
    }
    std::uint32_t x() { return op(tape::Op::X); }
    std::uint32_t y() { return op(tape::Op::Y); }
    std::uint32_t z() { return op(tape::Op::Z); }

    /// hfSphere(x, c, r) lowered: r^2 - ((x - cx)^2 + (y - cy)^2 + (z - cz)^2).
    std::uint32_t sphere(double cx, double cy, double cz, double r) {
        using tape::Op;
        const std::uint32_t dx = op(Op::Square, op(Op::Sub, x(), constant(cx)));
        const std::uint32_t dy = op(Op::Square, op(Op::Sub, y(), constant(cy)));
        const std::uint32_t sum = op(Op::Add, dx, dy);
        const std::uint32_t dz = op(Op::Square, op(Op::Sub, z(), constant(cz)));
        return op(Op::Sub, constant(r * r), op(Op::Add, sum, dz));
    }

    /// The tape so far with `field` (and `attributes` as s[1], s[2], ...).
    tape::Tape finish(std::uint32_t field, std::vector<std::uint32_t> attributes = {}) const {
        tape::Tape out = tape_;
        out.field = field;
        out.attributes = std::move(attributes);
        return out;
    }

  private:
    tape::Tape tape_;
};

/// A union of `count` unit-ish spheres along a helix, built depth-first (few live registers).
inline tape::Tape sphere_union(int count) {
    TapeBuilder b;
    std::uint32_t field = b.sphere(0.0, 0.0, 0.0, 0.5);
    for (int k = 1; k < count; ++k) {
        const double t = 0.7 * k;
        field = b.op(tape::Op::Union, field,
                     b.sphere(std::cos(t), std::sin(t), 0.05 * k - 1.0, 0.2 + 0.01 * (k % 7)));
    }
    return b.finish(field);
}

} // namespace hf::test
