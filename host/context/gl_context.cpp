#include "host/context/gl_context.hpp"

namespace hf::host {
std::string GlContext::gl_string(GLenum name) const {
    const GLubyte* text = gl_.glGetString(name);
    return text == nullptr ? "(unknown)" : reinterpret_cast<const char*>(text);
}

std::string GlContext::describe() const {
    return backend() + ": " + gl_string(GL_VENDOR) + ", " + gl_string(GL_RENDERER) + ", OpenGL " +
           gl_string(GL_VERSION);
}

bool GlContext::load_functions(std::string& error) {
    std::optional<GlFunctions> gl = load_gl_functions(loader(), error);
    if (!gl) {
        return false;
    }
    gl_ = *gl;
    GLint major = 0;
    GLint minor = 0;
    gl_.glGetIntegerv(GL_MAJOR_VERSION, &major);
    gl_.glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45) {
        error = "the context is OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                ", 4.5 is needed";
        return false;
    }
    return true;
}

} // namespace hf::host
