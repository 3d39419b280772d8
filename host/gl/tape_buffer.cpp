#include "host/gl/tape_buffer.hpp"

#include "hf2glsl/tape/gpu_tape.hpp"

namespace hf::host {

GlBuffer create_tape_buffer(const GlFunctions& gl, std::span<const std::uint32_t> words) {
    GLuint id = 0;
    gl.glCreateBuffers(1, &id);
    gl.glNamedBufferStorage(id, static_cast<GLsizeiptr>(words.size_bytes()), words.data(), 0);
    return GlBuffer(gl, id);
}

void bind_tape_buffer(const GlFunctions& gl, const GlBuffer& buffer) {
    gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tape::k_gpu_tape_binding, buffer.id());
}

void bind_tape_tiles_buffer(const GlFunctions& gl, const GlBuffer& buffer) {
    gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tape::k_gpu_tape_tiles_binding, buffer.id());
}

} // namespace hf::host
