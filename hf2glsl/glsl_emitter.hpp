#pragma once
// Checked program -> GLSL 4.50 source defining `float hf_model(vec3 p)`.

#include <string>

#include "hf2glsl/checked_program.hpp"

namespace hf {

/// The whole generated source, without a #version line: the library prelude, the helpers and
/// template instances the model uses, one function per object up to the chosen one, the
/// `uniform float u_a[N]` parameters and hf_model. Deterministic: the same program gives the same
/// text. Names: objects hf_o_<name>, variables v_<name>, "assigned" flags d_<name>,
/// temporaries t<n>; a name containing "__" (reserved in GLSL) is escaped and prefixed w_ / hf_w_.
std::string emit_glsl(const CheckedProgram& program);

} // namespace hf
