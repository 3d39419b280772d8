#pragma once
// --gl-device of `hfsketch render` and `hfsketch bench`: which EGL device to render on, or
// `list` to print the devices EGL offers.

#include <iosfwd>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace hf::tool {

/// --gl-device as parsed: not given (both empty), `list`, or a device number.
struct GlDeviceChoice {
    bool list = false;
    std::optional<int> device;
};

/// Adds --gl-device to `command`, filling `text` when it is parsed.
void add_gl_device_option(CLI::App& command, std::string& text);

/// The choice that `text` (--gl-device as typed, empty when not given) names. Throws UsageError
/// ("bad --gl-device 'x': expected list or a device number") when it is neither, and ("bad
/// --gl-device '3': there is no EGL device 3: EGL offers device 0") for a device number EGL
/// does not offer.
GlDeviceChoice parse_gl_device(const std::string& text);

/// Prints one line per EGL device to `out`: host::describe_egl_device, then "; GL: <vendor>,
/// <renderer>, OpenGL <version>" of a context made on it, or "; no OpenGL 4.5 core context
/// (<why>)". "EGL offers no devices" when there are none. Returns false and sets `error` when
/// EGL cannot list devices.
bool print_gl_devices(std::ostream& out, std::string& error);

/// The GL that `hfsketch render` uses by default, for --version: "GL: " and GlContext::describe()
/// of the EGL context it makes, or "GL: none (<why no context can be made>)".
std::string describe_default_gl();

} // namespace hf::tool
