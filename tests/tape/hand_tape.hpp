#pragma once
// Tapes written by hand for the tape tests (the shape the lowering gives: SSA in order, guards
// the path conditions of the branches): the coordinates, constants, operations and spheres.

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "hf2glsl/tape/tape.hpp"

namespace hf::test {

/// Appends instructions to one tape as written (no folding, no sharing); each call returns the
/// new register.
class HandTape {
  public:
    std::uint32_t constant(double v) {
        tape::Instruction in;
        in.constant = v;
        return push(in);
    }
    std::uint32_t x() { return op(tape::Op::X); }
    std::uint32_t y() { return op(tape::Op::Y); }
    std::uint32_t z() { return op(tape::Op::Z); }
    std::uint32_t op(tape::Op o, std::uint32_t a = tape::k_none, std::uint32_t b = tape::k_none,
                     std::uint32_t c = tape::k_none, std::uint32_t guard = tape::k_none) {
        return push({o, a, b, c, guard, 0.0});
    }
    /// r^2 - (x - cx)^2 - (y - cy)^2 - (z - cz)^2 (>= 0 inside), 13 instructions on the given
    /// coordinate registers.
    std::uint32_t sphere(const std::uint32_t (&p)[3], glm::dvec3 centre, double radius) {
        std::uint32_t sum = tape::k_none;
        for (int axis = 0; axis < 3; ++axis) {
            const std::uint32_t d = op(tape::Op::Sub, p[axis], constant(centre[axis]));
            const std::uint32_t square = op(tape::Op::Square, d);
            sum = sum == tape::k_none ? square : op(tape::Op::Add, sum, square);
        }
        return op(tape::Op::Sub, constant(radius * radius), sum);
    }
    /// o(o(o(r0, r1), r2), ...) over `registers` (at least one).
    std::uint32_t chain(tape::Op o, std::span<const std::uint32_t> registers) {
        std::uint32_t r = registers[0];
        for (std::size_t k = 1; k < registers.size(); ++k) {
            r = op(o, r, registers[k]);
        }
        return r;
    }
    /// The tape with `field` as its field.
    tape::Tape finish(std::uint32_t field) {
        tape_.field = field;
        return tape_;
    }

  private:
    std::uint32_t push(const tape::Instruction& in) {
        tape_.instructions.push_back(in);
        return static_cast<std::uint32_t>(tape_.instructions.size() - 1);
    }
    tape::Tape tape_;
};

} // namespace hf::test
