// Context factories of the backends this build has no library for: they always fail, with a
// message that says what to install.

#include "host/context/egl_context.hpp"
#include "host/context/osmesa_context.hpp"

namespace hf::host {

#ifndef HFSKETCH_HAVE_EGL
std::vector<EglDeviceInfo> list_egl_devices(std::string& why) {
    why = "hfsketch was built without EGL (install libegl-dev and reconfigure)";
    return {};
}

std::unique_ptr<GlContext> create_egl_surfaceless_context(std::string& error,
                                                          const EglContextOptions&) {
    error = "no GL context available: hfsketch was built without EGL (install libegl-dev and "
            "reconfigure)";
    return nullptr;
}
#endif

#ifndef HFSKETCH_HAVE_OSMESA
std::unique_ptr<GlContext> create_osmesa_context(std::string& error) {
    error = "no GL context available: hfsketch was built without OSMesa (install libosmesa6-dev "
            "and reconfigure)";
    return nullptr;
}
#endif

} // namespace hf::host
