#include "host/tool/gl_device_cli.hpp"

#include <ostream>
#include <vector>

#include "host/context/egl_context.hpp"
#include "host/tool/render_options_cli.hpp"

namespace hf::tool {

void add_gl_device_option(CLI::App& command, std::string& text) {
    command.add_option("--gl-device", text,
                       "EGL device to render on, alone (no fallback), or 'list' to print every "
                       "device EGL offers and exit; default: a hardware device, then Mesa's "
                       "surfaceless platform, then the default display, software devices last "
                       "(--gl egl)");
}

GlDeviceChoice parse_gl_device(const std::string& text) {
    if (text.empty()) {
        return {};
    }
    if (text == "list") {
        return {true, std::nullopt};
    }
    const bool digits =
        text.size() <= 6 && text.find_first_not_of("0123456789") == std::string::npos;
    if (!digits) {
        throw UsageError{"bad --gl-device '" + text + "': expected list or a device number"};
    }
    const int device = std::stoi(text);
    std::string why;
    const std::vector<host::EglDeviceInfo> devices = host::list_egl_devices(why);
    if (!why.empty()) {
        throw UsageError{"bad --gl-device '" + text + "': cannot list EGL devices: " + why};
    }
    if (device >= static_cast<int>(devices.size())) {
        throw UsageError{"bad --gl-device '" + text +
                         "': " + host::no_such_egl_device(device, devices)};
    }
    return {false, device};
}

bool print_gl_devices(std::ostream& out, std::string& error) {
    std::string why;
    const std::vector<host::EglDeviceInfo> devices = host::list_egl_devices(why);
    if (!why.empty()) {
        error = "cannot list EGL devices: " + why;
        return false;
    }
    if (devices.empty()) {
        out << "EGL offers no devices\n";
    }
    for (const host::EglDeviceInfo& device : devices) {
        out << host::describe_egl_device(device);
        std::string context_error;
        const std::unique_ptr<host::GlContext> context =
            host::create_egl_surfaceless_context(context_error, {device.index});
        if (context) {
            out << "; GL: " << context->gl_string(GL_VENDOR) << ", "
                << context->gl_string(GL_RENDERER) << ", OpenGL " << context->gl_string(GL_VERSION)
                << "\n";
        } else {
            const std::string prefix = "no GL context available: ";
            if (context_error.rfind(prefix, 0) == 0) {
                context_error.erase(0, prefix.size());
            }
            out << "; no OpenGL 4.5 core context (" << context_error << ")\n";
        }
    }
    return true;
}

std::string describe_default_gl() {
    std::string error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    return context ? "GL: " + context->describe() : "GL: none (" + error + ")";
}

} // namespace hf::tool
