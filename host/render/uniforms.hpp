#pragma once
// Setting one GL program's uniforms by name, for the GPU renderer's passes
// (gpu_passes/, gpu_renderer_tape.cpp).

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "host/gl/gl_functions.hpp"

namespace hf::render {

/// Sets the uniforms of one program by name; names the compiler removed are skipped (GL
/// ignores location -1). Floating-point values are set as float.
class Uniforms {
  public:
    /// The uniforms of `program`, set with `gl` (which must outlive this).
    Uniforms(const host::GlFunctions& gl, GLuint program) : gl_(gl), program_(program) {}

    /// An int, bool (0 or 1) or uint uniform.
    void set(const char* name, int value) const {
        gl_.glProgramUniform1i(program_, location(name), value);
    }
    void set(const char* name, bool value) const { set(name, value ? 1 : 0); }
    void set(const char* name, std::uint32_t value) const {
        gl_.glProgramUniform1ui(program_, location(name), value);
    }
    /// A float or vec3 uniform.
    void set(const char* name, double value) const {
        gl_.glProgramUniform1f(program_, location(name), static_cast<float>(value));
    }
    void set(const char* name, const glm::dvec3& value) const {
        gl_.glProgramUniform3f(program_, location(name), static_cast<float>(value.x),
                               static_cast<float>(value.y), static_cast<float>(value.z));
    }
    /// An ivec2 or vec2 uniform.
    void set(const char* name, int x, int y) const {
        gl_.glProgramUniform2i(program_, location(name), x, y);
    }
    void set(const char* name, double x, double y) const {
        gl_.glProgramUniform2f(program_, location(name), static_cast<float>(x),
                               static_cast<float>(y));
    }
    /// A float array uniform, `values.size()` elements from element 0.
    void set(const char* name, const std::vector<float>& values) const {
        gl_.glProgramUniform1fv(program_, location(name), static_cast<GLsizei>(values.size()),
                                values.data());
    }

  private:
    GLint location(const char* name) const { return gl_.glGetUniformLocation(program_, name); }

    const host::GlFunctions& gl_;
    GLuint program_;
};

} // namespace hf::render
