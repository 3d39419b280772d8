#pragma once
// Checked program -> GLSL 4.50 source defining `float hf_model(vec3 p)`.

#include <cstddef>
#include <string>
#include <vector>

#include "hf2glsl/checked_program.hpp"

namespace hf {

/// What emit_glsl produced: the text and where in the model each of its lines came from.
struct GlslText {
    std::string text;
    /// Per line of `text` (index 0 is line 1): the byte offset in the model source of the
    /// statement (or object header, for the declarations and the entry point) that the line was
    /// made from; k_no_source_offset for the library and the generated prelude.
    std::vector<std::size_t> line_offsets;
};

/// The line_offsets entry of lines that no part of the model made.
inline constexpr std::size_t k_no_source_offset = static_cast<std::size_t>(-1);

/// The whole generated source, without a #version line: the library prelude, the helpers and
/// template instances the model uses, one function per object up to the chosen one, the
/// `uniform float u_a[N]` parameters and hf_model. Deterministic: the same program gives the same
/// text. Names: objects hf_o_<name>, variables v_<name>, "assigned" flags d_<name>,
/// temporaries t<n>; a name containing "__" (reserved in GLSL) is escaped and prefixed w_ / hf_w_.
GlslText emit_glsl(const CheckedProgram& program);

} // namespace hf
