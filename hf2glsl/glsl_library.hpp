#pragma once
// Instantiation of the GLSL library templates (conventions in glsl/library/README.md).

#include <span>
#include <string>

#include "hf2glsl/builtins.hpp"

namespace hf {

/// GLSL name of `builtin` called with arrays of these lengths (one entry per Array parameter,
/// in parameter order): glsl_name, then "_<len>" per array parameter ("hf_blobby_3_9_9_9_9_9").
/// Functions without array parameters keep glsl_name.
std::string glsl_instance_name(const Builtin& builtin, std::span<const int> array_lengths);

/// The function's definition from its file with HF_SUFFIX and HF_LEN_<k> replaced, where k is
/// the 0-based parameter index of an Array parameter.
std::string glsl_instance_text(const Builtin& builtin, std::span<const int> array_lengths);

/// GLSL name of the interval form of `builtin` (glsl_interval_file): glsl_name + "_iv", then
/// the suffix of glsl_instance_name ("hf_sphere_iv_3_3").
std::string glsl_interval_instance_name(const Builtin& builtin, std::span<const int> array_lengths);

/// The interval form's definition from glsl_interval_file, instantiated as glsl_instance_text
/// does (its function is named glsl_name + "_iv" + HF_SUFFIX in the file).
std::string glsl_interval_instance_text(const Builtin& builtin,
                                        std::span<const int> array_lengths);

/// Helper file text (no placeholders) of glsl/library/<file>.
std::string glsl_library_file(std::string_view file);

} // namespace hf
