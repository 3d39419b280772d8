#pragma once
// Access to the shader files of glsl/, embedded at build time.

#include <string>
#include <string_view>

namespace hf {

/// Text of the shader file `name`, relative to glsl/ ("library/core.glsl"). When the environment
/// variable HFSKETCH_GLSL_DIR names a folder, the file is read from there instead (for editing
/// shaders without rebuilding). Throws std::runtime_error when the file does not exist.
std::string glsl_source(std::string_view name);

} // namespace hf
