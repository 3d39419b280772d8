#pragma once
// Each tape operation's step in the interpreter shader (glsl/tape/tape_point.glsl and
// tape_interval.glsl): its GLSL in the point and in the interval form, one row an operation of
// HF_TAPE_OPS, from which interpreter_glsl writes the steps' case lists.

#include <cstdint>
#include <string>

#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// The GLSL statements of `op`'s point step: they read the operands' values a, b, c (float),
/// the instruction's words w and the point p, and set v (float) or call hf_fail().
const char* point_glsl(Op op);

/// The GLSL statements of `op`'s interval step: they read the operands' intervals a, b, c
/// (vec2), w and the box hf_tape_box_x, _y, _z, and set v (vec2) or call hf_fail().
const char* interval_glsl(Op op);

/// The case list of a step, in HF_TAPE_OPS order within each group: one line
/// "HF_TAPE_CASE(HF_OP_<name>) <statements>" for each operation of the groups `op_groups` has
/// (op_group; those of group 0 always), the interval form's statements where `interval`.
std::string interpreter_cases(bool interval, std::uint32_t op_groups);

} // namespace hf::tape
