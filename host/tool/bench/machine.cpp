#include "host/tool/bench/machine.hpp"

#include <ctime>
#include <fstream>
#include <sys/utsname.h>
#include <thread>

namespace hf::tool::bench {

namespace {

/// The first line of `path` that starts with `key`, after its "key: " (the first line, whole,
/// for an empty key); "unknown" when there is none.
std::string read_first_line(const std::string& path, const std::string& key) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (key.empty() || line.rfind(key, 0) == 0) {
            const std::size_t colon = line.find(':');
            return key.empty() || colon == std::string::npos ? line : line.substr(colon + 2);
        }
    }
    return "unknown";
}

} // namespace

Json machine_json(const host::GlContext& context) {
    utsname name{};
    uname(&name);
    return {{"cpu", read_first_line("/proc/cpuinfo", "model name")},
            {"cores", std::thread::hardware_concurrency()},
            {"os", std::string(name.sysname) + " " + name.release + " " + name.machine},
            {"gl", context.describe()},
            {"gl_vendor", context.gl_string(GL_VENDOR)},
            {"gl_renderer", context.gl_string(GL_RENDERER)},
            {"gl_version", context.gl_string(GL_VERSION)},
            {"load_average", read_first_line("/proc/loadavg", "")}};
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

} // namespace hf::tool::bench
