#pragma once
// A tape as the interpreter shader reads it (glsl/tape/, docs/tape.md): 32-bit words for a
// std430 shader storage buffer, registers allocated to the shader's register file.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hf2glsl/tape/tape.hpp"

namespace hf::tape {

/// The interpreter's register file size, K (a power of two, at most 128).
inline constexpr int k_gpu_registers = 128;
/// The encoded instruction count is a multiple of this (padding writes a scratch slot), so that
/// the interpreter may run any unroll factor up to it.
inline constexpr int k_gpu_tape_pad = 16;
/// The shader storage buffer binding the interpreter reads the tape from.
inline constexpr unsigned k_gpu_tape_binding = 5;
/// The shader storage buffer binding of the per-tile tapes' table (glsl/tape/tape_tiles.glsl).
inline constexpr unsigned k_gpu_tape_tiles_binding = 6;

/// The groups of operations an interpreter may leave out, as bits: llvmpipe runs every
/// operation an interpreter has at every step, so each group costs every instruction time.
inline constexpr std::uint32_t k_logic_ops = 1;        ///< not, sign, comparisons, select, fail_if
inline constexpr std::uint32_t k_rounding_ops = 2;     ///< ceil, floor, int, frac, round, mod
inline constexpr std::uint32_t k_exponential_ops = 4;  ///< exp, log, logd, sinh, cosh, tanh, pow
inline constexpr std::uint32_t k_trigonometry_ops = 8; ///< sin, cos, tan, asin, acos, atan, atan2
inline constexpr std::uint32_t k_all_ops = 15;

/// The group bit of `op`; 0 for the operations every interpreter has (constants, x, y, z,
/// arithmetic, sqrt, abs, min, max and the R-functions).
std::uint32_t op_group(Op op);

/// The buffer's words and what the encoding found.
struct GpuTape {
    /// glsl/tape/tape_buffer.glsl's layout: the header (instruction count, field slot, number
    /// of s, index of instruction 0 in the code), the s slots two a pair, two words an
    /// instruction.
    std::vector<std::uint32_t> words;
    /// Instructions after padding.
    std::uint32_t instructions = 0;
    /// Register slots the tape uses.
    int slots_used = 0;
    /// The groups of operations its instructions need (op_group).
    std::uint32_t op_groups = 0;
};

/// A part of a tape buffer the interpreter runs (glsl/tape/tape_tiles.glsl's table entry).
struct GpuTapeEntry {
    /// Index in the buffer's code of its first instruction.
    std::uint32_t first = 0;
    /// Instructions after padding.
    std::uint32_t instructions = 0;
    /// The slot of its field.
    std::uint32_t field_slot = 0;

    /// Appends the entry's four words (first, instructions, field slot, 0) to `table`.
    void append_to(std::vector<std::uint32_t>& table) const;
};

/// The words of `tape` for an interpreter of `registers` slots (a power of two from 8 to 128).
/// Returns nullopt and sets `error` when the tape needs more slots (the caller then keeps the
/// GLSL path) or is malformed (allocate_registers).
std::optional<GpuTape> encode_for_gpu(const Tape& tape, std::string& error,
                                      int registers = k_gpu_registers);

/// The entry of the whole tape `whole` (its code from instruction 0).
GpuTapeEntry whole_tape_entry(const GpuTape& whole);

/// Encodes `tape` as encode_for_gpu does and appends its instructions (not its header or s
/// slots) to `buffer`, which holds the words of a GpuTape and whatever was appended after them.
/// Returns where they lie; nullopt, with `error` set and `buffer` unchanged, as encode_for_gpu.
std::optional<GpuTapeEntry> append_tape_code(const Tape& tape, std::vector<std::uint32_t>& buffer,
                                             std::string& error, int registers = k_gpu_registers);

} // namespace hf::tape
