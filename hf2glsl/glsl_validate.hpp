#pragma once
// Compiling generated GLSL with glslang (linked as a library), to catch emitter bugs before a
// driver sees the shader.

#include <string>

namespace hf {

/// Outcome of one validation: `log` holds glslang's messages when `ok` is false.
struct GlslCheck {
    bool ok = false;
    std::string log;
};

/// Compiles and links `full_source`, a complete fragment shader including its `#version 450`
/// line, as desktop GLSL 4.50 core. Thread-safe; glslang is initialised on first use.
GlslCheck validate_glsl_fragment(const std::string& full_source);

} // namespace hf
