#include "host/gl/gl_object.hpp"

namespace hf::host {

void delete_gl_object(const GlFunctions& gl, GlObjectKind kind, GLuint id) {
    switch (kind) {
    case GlObjectKind::Shader:
        gl.glDeleteShader(id);
        return;
    case GlObjectKind::Program:
        gl.glDeleteProgram(id);
        return;
    case GlObjectKind::Texture:
        gl.glDeleteTextures(1, &id);
        return;
    case GlObjectKind::Framebuffer:
        gl.glDeleteFramebuffers(1, &id);
        return;
    case GlObjectKind::VertexArray:
        gl.glDeleteVertexArrays(1, &id);
        return;
    case GlObjectKind::Buffer:
        gl.glDeleteBuffers(1, &id);
        return;
    }
}

} // namespace hf::host
