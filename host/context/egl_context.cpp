#include "host/context/egl_context.hpp"

#include <algorithm>
#include <string_view>

// Keeps eglplatform.h from including the X11 headers, whose macros (None, Bool, Status) break
// C++ code.
#define EGL_NO_X11 1
#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace hf::host {
namespace {

const char* egl_error_name(EGLint code) {
    switch (code) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
        return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
        return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
        return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
        return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
        return "EGL_CONTEXT_LOST";
    default:
        return "unknown EGL error";
    }
}

/// "<call> failed (EGL_BAD_MATCH)" with the thread's current EGL error.
std::string egl_failure(const char* call) {
    return std::string(call) + " failed (" + egl_error_name(eglGetError()) + ")";
}

/// Whether the space-separated extension list `list` (may be null) contains `name`.
bool has_extension(const char* list, std::string_view name) {
    std::string_view rest = list == nullptr ? "" : list;
    while (!rest.empty()) {
        const std::size_t end = std::min(rest.find(' '), rest.size());
        if (rest.substr(0, end) == name) {
            return true;
        }
        rest.remove_prefix(std::min(end + 1, rest.size()));
    }
    return false;
}

const char* platform_name(EglPlatform platform) {
    switch (platform) {
    case EglPlatform::Device:
        return "device platform";
    case EglPlatform::Surfaceless:
        return "surfaceless platform";
    case EglPlatform::DefaultDisplay:
        return "default display";
    }
    return "unknown platform";
}

/// "device platform (device 2)", "surfaceless platform": an attempt as messages name it.
std::string attempt_name(const EglAttempt& attempt) {
    return attempt.platform == EglPlatform::Device
               ? std::string(platform_name(attempt.platform)) + " (device " +
                     std::to_string(attempt.device) + ")"
               : platform_name(attempt.platform);
}

void* egl_loader(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

/// A display to try and the words that name it in messages.
struct DisplayCandidate {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string name;
};

/// An EGL context on an initialised display. The display stays initialised when the context is
/// destroyed: EGL displays are process-wide, shared by every context made on them, and EGL
/// terminates them at exit. (Terminating here would break other live contexts on the display,
/// and Mesa would unload its driver each time.)
class EglContext final : public GlContext {
  public:
    EglContext(EGLDisplay display, EGLContext context, std::string platform)
        : display_(display), context_(context), platform_(std::move(platform)) {}

    ~EglContext() override {
        if (eglGetCurrentContext() == context_) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        eglDestroyContext(display_, context_);
    }

    /// Makes the context current and loads the GL functions.
    bool initialise(std::string& error) { return make_current(error) && load_functions(error); }

    bool make_current(std::string& error) override {
        if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
            error = egl_failure("eglMakeCurrent");
            return false;
        }
        return true;
    }

    GlLoader loader() const override { return egl_loader; }

    std::string backend() const override { return "EGL, " + platform_; }

    std::string software_fallback() const override { return software_fallback_; }

    void set_software_fallback(std::string sentence) { software_fallback_ = std::move(sentence); }

  private:
    EGLDisplay display_;
    EGLContext context_;
    std::string platform_;
    std::string software_fallback_;
};

/// An OpenGL 4.5 core context on the initialised `display`; EGL_NO_CONTEXT and `error` when
/// the display cannot give one.
EGLContext create_core_context(EGLDisplay display, std::string& error) {
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
        error = "EGL_KHR_surfaceless_context is not supported";
        return EGL_NO_CONTEXT;
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
        error = egl_failure("eglBindAPI(EGL_OPENGL_API)");
        return EGL_NO_CONTEXT;
    }
    // EGL_SURFACE_TYPE is a mask that configs must contain: 0 accepts configs without surfaces.
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                        EGL_NONE};
    EGLConfig config = nullptr;
    EGLint config_count = 0;
    if (eglChooseConfig(display, config_attributes, &config, 1, &config_count) != EGL_TRUE) {
        error = egl_failure("eglChooseConfig");
        return EGL_NO_CONTEXT;
    }
    if (config_count == 0) {
        error = "no EGL config renders OpenGL";
        return EGL_NO_CONTEXT;
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
    if (context == EGL_NO_CONTEXT) {
        error = egl_failure("eglCreateContext(OpenGL 4.5 core)");
    }
    return context;
}

/// A current context on `candidate` (a display), or nullptr with `error` saying why not.
std::unique_ptr<EglContext> try_display(const DisplayCandidate& candidate, std::string& error) {
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(candidate.display, &major, &minor) != EGL_TRUE) {
        error = egl_failure("eglInitialize");
        return nullptr;
    }
    EGLContext egl_context = create_core_context(candidate.display, error);
    if (egl_context == EGL_NO_CONTEXT) {
        return nullptr;
    }
    auto context = std::make_unique<EglContext>(candidate.display, egl_context, candidate.name);
    if (!context->initialise(error)) {
        return nullptr;
    }
    return context;
}

/// The client extensions and eglGetPlatformDisplayEXT, when EGL_EXT_platform_base has it.
struct PlatformBase {
    const char* client_extensions = nullptr;
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;

    PlatformBase() {
        client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (client_extensions == nullptr) {
            eglGetError(); // No EGL_EXT_client_extensions: clear the error and carry on without.
        }
        if (has_extension(client_extensions, "EGL_EXT_platform_base")) {
            get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
                eglGetProcAddress("eglGetPlatformDisplayEXT"));
        }
    }

    bool has(std::string_view extension) const {
        return get_platform_display != nullptr && has_extension(client_extensions, extension);
    }
};

/// The devices of EGL_EXT_device_enumeration: their handles and descriptions, index for index.
struct EglDevices {
    std::vector<EGLDeviceEXT> handles;
    std::vector<EglDeviceInfo> infos;
};

/// A string of `device` (nullptr: "") without leaving an EGL error behind.
std::string device_string(PFNEGLQUERYDEVICESTRINGEXTPROC query, EGLDeviceEXT device, EGLint name) {
    const char* text = query(device, name);
    if (text == nullptr) {
        eglGetError();
        return "";
    }
    return text;
}

/// Every device EGL offers; none with `why` set when it cannot list them.
EglDevices enumerate_devices(const PlatformBase& base, std::string& why) {
    const auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    const auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!base.has("EGL_EXT_platform_device") || !query_devices || !query_string) {
        why = "EGL_EXT_platform_device is not supported";
        return {};
    }
    EGLint count = 0;
    if (query_devices(0, nullptr, &count) != EGL_TRUE) {
        why = egl_failure("eglQueryDevicesEXT");
        return {};
    }
    EglDevices devices;
    devices.handles.resize(static_cast<std::size_t>(std::max(count, 0)));
    if (count > 0 && query_devices(count, devices.handles.data(), &count) != EGL_TRUE) {
        why = egl_failure("eglQueryDevicesEXT");
        return {};
    }
    devices.handles.resize(static_cast<std::size_t>(std::max(count, 0)));
    for (std::size_t i = 0; i < devices.handles.size(); ++i) {
        const EGLDeviceEXT handle = devices.handles[i];
        const std::string extensions = device_string(query_string, handle, EGL_EXTENSIONS);
        EglDeviceInfo info;
        info.index = static_cast<int>(i);
        info.software = has_extension(extensions.c_str(), "EGL_MESA_device_software");
        if (has_extension(extensions.c_str(), "EGL_EXT_device_drm")) {
            info.drm_node = device_string(query_string, handle, EGL_DRM_DEVICE_FILE_EXT);
        }
        if (info.drm_node.empty() &&
            has_extension(extensions.c_str(), "EGL_EXT_device_drm_render_node")) {
            info.drm_node = device_string(query_string, handle, EGL_DRM_RENDER_NODE_FILE_EXT);
        }
        if (has_extension(extensions.c_str(), "EGL_EXT_device_query_name")) {
            info.vendor = device_string(query_string, handle, EGL_VENDOR);
            info.renderer = device_string(query_string, handle, EGL_RENDERER_EXT);
        }
        devices.infos.push_back(std::move(info));
    }
    return devices;
}

/// The display of `attempt`; EGL_NO_DISPLAY with `error` set when EGL gives none.
EGLDisplay attempt_display(const EglAttempt& attempt, const PlatformBase& base,
                           const EglDevices& devices, std::string& error) {
    EGLDisplay display = EGL_NO_DISPLAY;
    switch (attempt.platform) {
    case EglPlatform::Device:
        display = base.get_platform_display(
            EGL_PLATFORM_DEVICE_EXT, devices.handles[static_cast<std::size_t>(attempt.device)],
            nullptr);
        break;
    case EglPlatform::Surfaceless:
        if (!base.has("EGL_MESA_platform_surfaceless")) {
            error = "EGL_MESA_platform_surfaceless is not supported";
            return EGL_NO_DISPLAY;
        }
        display =
            base.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        break;
    case EglPlatform::DefaultDisplay:
        display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        if (display == EGL_NO_DISPLAY) {
            error = egl_failure("eglGetDisplay");
        }
        return display;
    }
    if (display == EGL_NO_DISPLAY) {
        error = egl_failure("eglGetPlatformDisplayEXT");
    }
    return display;
}

} // namespace

std::vector<EglDeviceInfo> list_egl_devices(std::string& why) {
    return enumerate_devices(PlatformBase{}, why).infos;
}

std::unique_ptr<GlContext> create_egl_surfaceless_context(std::string& error,
                                                          const EglContextOptions& options) {
    const PlatformBase base;
    std::string reasons;
    const auto add_reason = [&](const std::string& what, const std::string& why) {
        reasons += (reasons.empty() ? "" : "; ") + what + ": " + why;
    };
    std::string devices_why;
    const EglDevices devices = enumerate_devices(base, devices_why);
    if (!devices_why.empty() || devices.infos.empty()) {
        add_reason(platform_name(EglPlatform::Device),
                   devices_why.empty() ? "EGL offers no devices" : devices_why);
    }
    const std::vector<EglAttempt> order = egl_attempt_order(devices.infos, options.device);
    if (options.device && order.empty()) {
        error = "no GL context available: " + no_such_egl_device(*options.device, devices.infos);
        return nullptr;
    }
    for (const EglAttempt& attempt : order) {
        std::string why;
        const DisplayCandidate candidate{attempt_display(attempt, base, devices, why),
                                         attempt_name(attempt)};
        if (candidate.display == EGL_NO_DISPLAY) {
            add_reason(candidate.name, why);
            continue;
        }
        std::unique_ptr<EglContext> context = try_display(candidate, why);
        if (!context) {
            add_reason(candidate.name, why);
            continue;
        }
        const std::string renderer = context->gl_string(GL_RENDERER);
        if (is_software_fallback(devices.infos, attempt, renderer, options.device)) {
            context->set_software_fallback("rendering in software (" + renderer +
                                           ") although EGL offers a hardware device: " + reasons);
        }
        return context;
    }
    error = "no GL context available: " + (reasons.empty() ? "no EGL platform to try" : reasons);
    return nullptr;
}

} // namespace hf::host
