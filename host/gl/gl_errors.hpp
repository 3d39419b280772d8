#pragma once
// Reading the GL error flags.

#include <string>
#include <string_view>

#include "host/gl/gl_functions.hpp"

namespace hf::host {

/// Name of a glGetError code ("GL_INVALID_OPERATION"), or its number in hex when unknown.
std::string gl_error_name(GLenum code);

/// Clears every pending GL error flag. Returns true when there was none; otherwise sets `error`
/// to "<what>: GL error GL_INVALID_VALUE, GL_..." and returns false.
bool check_gl_errors(const GlFunctions& gl, std::string_view what, std::string& error);

} // namespace hf::host
