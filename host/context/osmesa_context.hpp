#pragma once
// Headless OpenGL 4.5 core contexts through OSMesa (Mesa's software rasteriser, no EGL or
// window system needed): render into framebuffer objects.

#include <memory>
#include <string>

#include "host/context/gl_context.hpp"

namespace hf::host {

/// Makes an OpenGL 4.5 core OSMesa context current on the calling thread, with a small RGBA
/// buffer as its (unused) default framebuffer. Returns nullptr and sets `error` to
/// "no GL context available: <reason>" when none can be made, also when hfsketch was built
/// without OSMesa.
std::unique_ptr<GlContext> create_osmesa_context(std::string& error);

} // namespace hf::host
