#pragma once
// Owning handles for GL objects. A handle deletes its object when it is destroyed, so the
// context that made the object must still exist and be current then: destroy handles before
// their context.

#include <utility>

#include "host/gl/gl_functions.hpp"

namespace hf::host {

/// The kinds of GL object the handles own.
enum class GlObjectKind { Shader, Program, Texture, Framebuffer, VertexArray, Buffer };

/// Deletes object `id` of `kind` with the matching glDelete* function.
void delete_gl_object(const GlFunctions& gl, GlObjectKind kind, GLuint id);

/// Move-only owner of one GL object name; 0 means empty.
template <GlObjectKind Kind> class GlObject {
  public:
    GlObject() = default;
    /// Takes ownership of `id`, which `gl`'s context created.
    GlObject(const GlFunctions& gl, GLuint id) : gl_(&gl), id_(id) {}
    ~GlObject() { reset(); }
    GlObject(GlObject&& other) noexcept : gl_(other.gl_), id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            gl_ = other.gl_;
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    /// The GL name, 0 when empty.
    GLuint id() const { return id_; }

    /// Deletes the object now; the handle is empty afterwards.
    void reset() {
        if (id_ != 0) {
            delete_gl_object(*gl_, Kind, id_);
            id_ = 0;
        }
    }

  private:
    const GlFunctions* gl_ = nullptr;
    GLuint id_ = 0;
};

/// Handles of each kind.
using GlShader = GlObject<GlObjectKind::Shader>;
using GlProgram = GlObject<GlObjectKind::Program>;
using GlTexture = GlObject<GlObjectKind::Texture>;
using GlFramebuffer = GlObject<GlObjectKind::Framebuffer>;
using GlVertexArray = GlObject<GlObjectKind::VertexArray>;
using GlBuffer = GlObject<GlObjectKind::Buffer>;

} // namespace hf::host
