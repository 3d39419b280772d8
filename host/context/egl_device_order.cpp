#include "host/context/egl_device_order.hpp"

namespace hf::host {

std::vector<EglAttempt> egl_attempt_order(const std::vector<EglDeviceInfo>& devices,
                                          std::optional<int> chosen) {
    std::vector<EglAttempt> order;
    if (chosen) {
        for (const EglDeviceInfo& device : devices) {
            if (device.index == *chosen) {
                order.push_back({EglPlatform::Device, device.index});
            }
        }
        return order;
    }
    for (const EglDeviceInfo& device : devices) {
        if (!device.software) {
            order.push_back({EglPlatform::Device, device.index});
        }
    }
    // Before the software devices: on a machine with Mesa only, both are llvmpipe, and the
    // surfaceless platform is what hfsketch always used there.
    order.push_back({EglPlatform::Surfaceless});
    order.push_back({EglPlatform::DefaultDisplay});
    for (const EglDeviceInfo& device : devices) {
        if (device.software) {
            order.push_back({EglPlatform::Device, device.index});
        }
    }
    return order;
}

bool is_software_renderer(const std::string& gl_renderer) {
    for (const char* name : {"llvmpipe", "softpipe", "Software Rasterizer"}) {
        if (gl_renderer.find(name) != std::string::npos) {
            return true;
        }
    }
    return gl_renderer.rfind("SWR", 0) == 0;
}

std::string no_such_egl_device(int chosen, const std::vector<EglDeviceInfo>& devices) {
    std::string text = "there is no EGL device " + std::to_string(chosen) + " (EGL offers ";
    if (devices.empty()) {
        return text + "none)";
    }
    const std::string last = std::to_string(devices.back().index);
    return text + (devices.size() == 1 ? "device " + last : "devices 0 to " + last) + ")";
}

bool is_software_fallback(const std::vector<EglDeviceInfo>& devices, const EglAttempt& attempt,
                          const std::string& gl_renderer, std::optional<int> chosen) {
    if (chosen) {
        return false;
    }
    bool hardware_offered = false;
    bool software = is_software_renderer(gl_renderer);
    for (const EglDeviceInfo& device : devices) {
        hardware_offered = hardware_offered || !device.software;
        if (attempt.platform == EglPlatform::Device && attempt.device == device.index) {
            software = device.software;
        }
    }
    return hardware_offered && software;
}

std::string describe_egl_device(const EglDeviceInfo& device) {
    std::string text = "device " + std::to_string(device.index) + ": " +
                       (device.software ? "software" : "hardware") + ", " +
                       (device.drm_node.empty() ? "no DRM node" : device.drm_node);
    std::string name = device.vendor;
    if (!device.renderer.empty()) {
        name += (name.empty() ? "" : " ") + device.renderer;
    }
    return name.empty() ? text : text + ", " + name;
}

} // namespace hf::host
