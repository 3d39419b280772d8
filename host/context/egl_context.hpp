#pragma once
// Headless OpenGL 4.5 core contexts through EGL, with no surface: render into framebuffer
// objects. A GPU device first, software only when nothing else works (egl_device_order.hpp).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host/context/egl_device_order.hpp"
#include "host/context/gl_context.hpp"

namespace hf::host {

/// Options of create_egl_surfaceless_context.
struct EglContextOptions {
    /// The device to use, alone (--gl-device N); none: every display of egl_attempt_order's
    /// default order until one gives an OpenGL 4.5 core context.
    std::optional<int> device;
};

/// The devices EGL offers (EGL_EXT_device_enumeration), in EGL's order. Returns none and sets
/// `why` when EGL cannot list devices (the extension is missing, or hfsketch was built without
/// EGL).
std::vector<EglDeviceInfo> list_egl_devices(std::string& why);

/// Makes an OpenGL 4.5 core context current on the calling thread with EGL_NO_SURFACE. Returns
/// nullptr and sets `error` to "no GL context available: <why each display failed>" when none
/// can be made (also when options.device names no device, or hfsketch was built without EGL).
std::unique_ptr<GlContext> create_egl_surfaceless_context(std::string& error,
                                                          const EglContextOptions& options = {});

} // namespace hf::host
