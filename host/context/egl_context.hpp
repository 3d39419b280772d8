#pragma once
// Headless OpenGL 4.5 core contexts through EGL, with no surface: render into framebuffer
// objects.

#include <memory>
#include <string>
#include <vector>

#include "host/context/gl_context.hpp"

namespace hf::host {

/// Where an EGL display comes from.
enum class EglPlatform {
    /// EGL_PLATFORM_SURFACELESS_MESA: Mesa without a window system (llvmpipe on a CPU machine).
    Surfaceless,
    /// EGL_PLATFORM_DEVICE_EXT: one display per device (how NVIDIA's driver runs headless);
    /// hardware devices are tried before software ones.
    Device,
    /// eglGetDisplay(EGL_DEFAULT_DISPLAY).
    DefaultDisplay,
};

/// Options of create_egl_surfaceless_context.
struct EglContextOptions {
    /// Platforms to try, in order; the first that gives an OpenGL 4.5 core context wins.
    std::vector<EglPlatform> platforms{EglPlatform::Surfaceless, EglPlatform::Device,
                                       EglPlatform::DefaultDisplay};
};

/// Makes an OpenGL 4.5 core context current on the calling thread with EGL_NO_SURFACE. Returns
/// nullptr and sets `error` to "no GL context available: <why each platform failed>" when none
/// can be made, also when hfsketch was built without EGL.
std::unique_ptr<GlContext> create_egl_surfaceless_context(std::string& error,
                                                          const EglContextOptions& options = {});

} // namespace hf::host
