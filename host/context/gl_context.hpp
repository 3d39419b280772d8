#pragma once
// An OpenGL 4.5 core context, however it was made (EGL surfaceless, OSMesa, a window). Headless
// contexts have no usable default framebuffer: render into framebuffer objects.

#include <string>

#include "host/gl/gl_functions.hpp"

namespace hf::host {

/// One GL context and its function table. Made current on the creating thread; destroying it
/// releases the context, so destroy GL object handles first.
class GlContext {
  public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    /// Makes the context current on the calling thread. Returns false and sets `error` when the
    /// platform refuses.
    virtual bool make_current(std::string& error) = 0;

    /// The entry-point resolver of this context's platform.
    virtual GlLoader loader() const = 0;

    /// How the context was made ("EGL, surfaceless platform", "OSMesa").
    virtual std::string backend() const = 0;

    /// The GL functions, resolved when the context was made.
    const GlFunctions& gl() const { return gl_; }

    /// glGetString(`name`) of this context, which must be current; "(unknown)" when the driver
    /// gives none.
    std::string gl_string(GLenum name) const;

    /// "<backend>: <GL_VENDOR>, <GL_RENDERER>, OpenGL <GL_VERSION>" of this context, which must
    /// be current.
    std::string describe() const;

    /// A sentence when the context renders in software although a hardware device was
    /// offered, naming the renderer and why each hardware device failed; empty otherwise.
    virtual std::string software_fallback() const { return {}; }

  protected:
    GlContext() = default;

    /// Resolves gl_ through loader() and checks that the context is OpenGL 4.5 or later; the
    /// context must be current. Returns false and sets `error` when not.
    bool load_functions(std::string& error);

    GlFunctions gl_;
};

} // namespace hf::host
