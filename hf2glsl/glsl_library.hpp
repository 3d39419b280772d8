#pragma once
// Instantiation of the GLSL library templates (conventions in glsl/library/README.md).

#include <span>
#include <string>

#include "hf2glsl/builtins.hpp"

namespace hf {

/// Which parameters of a call are passed the same array as an earlier one, when the function
/// writes into one of them: `shared[k]` is the first parameter passed parameter k's array (k
/// itself for the others), one entry per parameter; empty when no array is shared. GLSL copies
/// `inout` arrays in and out, so such a call gets an instance whose shared parameters are one
/// parameter, and it reads what it wrote through either name, as the reference does in C.
using SharedArrays = std::span<const int>;

/// GLSL name of `builtin` called with arrays of these lengths (one entry per Array parameter,
/// in parameter order): glsl_name, then "_<len>" per array parameter ("hf_blobby_3_9_9_9_9_9"),
/// then "_<k>is<i>" for each parameter k that is parameter i (`shared`). Functions without array
/// parameters keep glsl_name.
std::string glsl_instance_name(const Builtin& builtin, std::span<const int> array_lengths,
                               SharedArrays shared = {});

/// The function's definition from its file with HF_SUFFIX and HF_LEN_<k> replaced, where k is
/// the 0-based parameter index of an Array parameter. A parameter k shared with i is left out
/// of the signature, and its name stands for i's (#define), which becomes `inout` if k was.
std::string glsl_instance_text(const Builtin& builtin, std::span<const int> array_lengths,
                               SharedArrays shared = {});

/// GLSL name of the interval form of `builtin` (glsl_interval_file): glsl_name + "_iv", then
/// the suffix of glsl_instance_name ("hf_sphere_iv_3_3").
std::string glsl_interval_instance_name(const Builtin& builtin, std::span<const int> array_lengths,
                                        SharedArrays shared = {});

/// The interval form's definition from glsl_interval_file, instantiated as glsl_instance_text
/// does (its function is named glsl_name + "_iv" + HF_SUFFIX in the file).
std::string glsl_interval_instance_text(const Builtin& builtin, std::span<const int> array_lengths,
                                        SharedArrays shared = {});

/// Helper file text (no placeholders) of glsl/library/<file>.
std::string glsl_library_file(std::string_view file);

} // namespace hf
