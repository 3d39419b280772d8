#pragma once
// The text of the tape interpreter shader (glsl/tape/, docs/tape.md): the same for every model
// of one s length, so that the driver compiles it once and its shader cache keeps it.

#include <string>

#include "hf2glsl/tape/gpu_tape.hpp"

namespace hf::tape {

/// How the interpreter picks an instruction's operation (glsl/tape/tape_dispatch.glsl).
enum class Dispatch { Switch = 0, IfChain = 1 };

/// The interpreter's compile-time choices; the defaults are the measured best (docs/tape.md).
struct InterpreterOptions {
    /// Register file size K: encode_for_gpu's `registers` must be the same.
    int registers = k_gpu_registers;
    /// Instructions per loop iteration of hf_model: 1, 2, 4, 8 or 16.
    int unroll = 8;
    /// Instructions per loop iteration of hf_model_interval: 1, 2, 4 or 8.
    int interval_unroll = 4;
    Dispatch dispatch = Dispatch::Switch;
    /// The optional operations it has (k_logic_ops | ...): a tape runs on an interpreter that
    /// has its GpuTape::op_groups. A handful of programs in all, each compiled once.
    std::uint32_t op_groups = k_all_ops;
    /// Also the per-tile tapes' table (glsl/tape/tape_tiles.glsl, which defines HF_TAPE_TILES
    /// for trace.frag).
    bool tile_tapes = false;
};

/// GLSL 4.50 text without a #version line that defines what hf2glsl's emitter defines for a
/// model (hf_model, hf_model_interval, hf_failed, and for s_length > 0 HF_S_LENGTH and
/// hf_model_attributes), reading the tape from the buffer at k_gpu_tape_binding. Throws
/// std::runtime_error when a shader file is missing (glsl_source).
std::string interpreter_glsl(int s_length, const InterpreterOptions& options = {});

} // namespace hf::tape
