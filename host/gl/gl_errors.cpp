#include "host/gl/gl_errors.hpp"

#include <cstdio>

namespace hf::host {

std::string gl_error_name(GLenum code) {
    switch (code) {
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
        return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
        return "GL_STACK_UNDERFLOW";
    case GL_CONTEXT_LOST:
        return "GL_CONTEXT_LOST";
    default: {
        char text[16];
        std::snprintf(text, sizeof text, "0x%04X", code);
        return text;
    }
    }
}

bool check_gl_errors(const GlFunctions& gl, std::string_view what, std::string& error) {
    // A lost context reports GL_CONTEXT_LOST on every call; the cap keeps this loop finite.
    constexpr int k_max_errors = 8;
    std::string names;
    for (int i = 0; i < k_max_errors; ++i) {
        const GLenum code = gl.glGetError();
        if (code == GL_NO_ERROR) {
            break;
        }
        names += (names.empty() ? "" : ", ") + gl_error_name(code);
    }
    if (names.empty()) {
        return true;
    }
    error = std::string(what) + ": GL error " + names;
    return false;
}

} // namespace hf::host
