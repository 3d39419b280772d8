#pragma once
// Which EGL displays a headless context is tried on, in which order: a pure function of the
// devices EGL offers, so that the choice can be tested without them.

#include <optional>
#include <string>
#include <vector>

namespace hf::host {

/// One EGL device (EGL_EXT_device_enumeration), as EGL describes it.
struct EglDeviceInfo {
    /// Position in eglQueryDevicesEXT's list: what --gl-device N names.
    int index = 0;
    /// EGL_MESA_device_software: a CPU rasteriser (Mesa's llvmpipe), not a GPU.
    bool software = false;
    /// EGL_DRM_DEVICE_FILE_EXT (else EGL_DRM_RENDER_NODE_FILE_EXT); empty when the device has
    /// none.
    std::string drm_node;
    /// EGL_VENDOR and EGL_RENDERER_EXT of the device (EGL_EXT_device_query_name); empty when
    /// the driver does not name its devices.
    std::string vendor;
    std::string renderer;
};

/// Where an EGL display comes from.
enum class EglPlatform {
    /// EGL_PLATFORM_DEVICE_EXT on one device (how NVIDIA's driver runs headless).
    Device,
    /// EGL_PLATFORM_SURFACELESS_MESA: Mesa without a window system (llvmpipe on a machine
    /// without a Mesa GPU driver, also where another vendor's GPU is present).
    Surfaceless,
    /// eglGetDisplay(EGL_DEFAULT_DISPLAY).
    DefaultDisplay,
};

/// One display to try: a platform, and for EglPlatform::Device the index of the device.
struct EglAttempt {
    EglPlatform platform = EglPlatform::Surfaceless;
    int device = -1;

    bool operator==(const EglAttempt&) const = default;
};

/// The displays to try, first to last, for the devices `devices`. With `chosen` set: that
/// device alone (none when `devices` has no such index). Otherwise every hardware device in
/// index order, then the surfaceless platform, then the default display, then the software
/// devices: software only when nothing else gives a context.
std::vector<EglAttempt> egl_attempt_order(const std::vector<EglDeviceInfo>& devices,
                                          std::optional<int> chosen = std::nullopt);

/// Whether `gl_renderer` (GL_RENDERER) names one of Mesa's CPU rasterisers: llvmpipe,
/// softpipe, swrast ("Software Rasterizer") or SWR, also under zink.
bool is_software_renderer(const std::string& gl_renderer);

/// "there is no EGL device N (EGL offers devices 0 to M)", "... (EGL offers device 0)" or "...
/// (EGL offers none)": why `chosen` names no device of `devices`.
std::string no_such_egl_device(int chosen, const std::vector<EglDeviceInfo>& devices);

/// Whether the context that `attempt` made, whose GL_RENDERER is `gl_renderer`, is a fall back
/// to software: it renders in software although `devices` has a hardware device, and the order
/// was the default one (`chosen` not set: a device the user picks is no fall back).
bool is_software_fallback(const std::vector<EglDeviceInfo>& devices, const EglAttempt& attempt,
                          const std::string& gl_renderer, std::optional<int> chosen);

/// "device N: hardware|software, <DRM node or 'no DRM node'>[, <vendor> <renderer>]": one
/// device as `--gl-device list` names it.
std::string describe_egl_device(const EglDeviceInfo& device);

} // namespace hf::host
