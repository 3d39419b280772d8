#pragma once
// Register allocation of a tape for the interpreter shader (docs/tape.md): the SSA registers
// mapped to a small register file by a linear scan over their last uses, as Fidget's register
// allocator does. A register's slot is free again after the instruction that reads it last, so
// that instruction may write its own value there (the shader reads operands first).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// Where each register of a tape lives in a register file.
struct RegisterAllocation {
    /// slots[i]: the slot of register i (instruction i's value).
    std::vector<std::uint32_t> slots;
    /// Slots the allocation uses (the largest slot + 1).
    int slots_used = 0;
    /// A slot that holds neither the field nor an attribute at the end: padding writes there.
    std::uint32_t scratch = 0;
};

/// The allocation of `tape` into `registers` slots, lowest free slot first; the field and the
/// attributes stay live to the end. Returns nullopt and sets `error` when more than `registers`
/// values are live at once (or no slot is left for padding), or when an operand is not a
/// register defined before its instruction.
std::optional<RegisterAllocation> allocate_registers(const Tape& tape, int registers,
                                                     std::string& error);

} // namespace hf::tape
