#include "host/gl/gl_functions.hpp"

namespace hf::host {

std::optional<GlFunctions> load_gl_functions(GlLoader loader, std::string& error) {
    GlFunctions gl;
    std::string missing;
#define HFSKETCH_GL_LOAD(type, name)                                                               \
    gl.name = reinterpret_cast<type>(loader(#name));                                               \
    if (gl.name == nullptr) {                                                                      \
        missing += missing.empty() ? #name : ", " #name;                                           \
    }
    HFSKETCH_GL_FUNCTIONS(HFSKETCH_GL_LOAD)
#undef HFSKETCH_GL_LOAD
    if (!missing.empty()) {
        error = "GL functions did not resolve: " + missing;
        return std::nullopt;
    }
    return gl;
}

} // namespace hf::host
