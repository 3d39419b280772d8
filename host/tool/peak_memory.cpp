#include "host/tool/peak_memory.hpp"

#include <sys/resource.h>

namespace hf::tool {

double peak_rss_mib() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) {
        return 0.0;
    }
    // Linux gives kilobytes (KiB).
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

} // namespace hf::tool
