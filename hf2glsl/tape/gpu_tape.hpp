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
inline constexpr int k_gpu_registers = 64;
/// The encoded instruction count is a multiple of this (padding writes a scratch slot), so that
/// the interpreter may run any unroll factor up to it.
inline constexpr int k_gpu_tape_pad = 16;
/// The shader storage buffer binding the interpreter reads the tape from.
inline constexpr unsigned k_gpu_tape_binding = 5;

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
};

/// The words of `tape` for an interpreter of `registers` slots (a power of two from 8 to 128).
/// Returns nullopt and sets `error` when the tape needs more slots (the caller then keeps the
/// GLSL path) or is malformed (allocate_registers).
std::optional<GpuTape> encode_for_gpu(const Tape& tape, std::string& error,
                                      int registers = k_gpu_registers);

} // namespace hf::tape
