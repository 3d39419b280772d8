#pragma once
// A tape's words (hf2glsl/tape/gpu_tape.hpp) in a shader storage buffer, where the interpreter
// shader reads them.

#include <cstdint>
#include <span>

#include "host/gl/gl_object.hpp"

namespace hf::host {

/// A buffer of immutable storage holding `words`, made with `gl`'s current context.
GlBuffer create_tape_buffer(const GlFunctions& gl, std::span<const std::uint32_t> words);

/// Binds `buffer` at the interpreter's binding (hf::tape::k_gpu_tape_binding), for the draws
/// that follow.
void bind_tape_buffer(const GlFunctions& gl, const GlBuffer& buffer);

/// Binds `buffer` (made by create_tape_buffer from the per-tile tapes' table) at the binding of
/// that table (hf::tape::k_gpu_tape_tiles_binding).
void bind_tape_tiles_buffer(const GlFunctions& gl, const GlBuffer& buffer);

} // namespace hf::host
