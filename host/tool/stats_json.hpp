#pragma once
// The --stats line of `hfsketch render`.

#include <string>

#include "host/render/image.hpp"

namespace hf::tool {

/// One JSON object on one line (no newline): `backend` (the one that drew: gpu or cpu), the counters of
/// `stats`, "tiles" (how many the picture was drawn in), "peak_rss_mib" (the process's peak
/// resident memory so far, MiB), "ms" with each pass's milliseconds in pass order, and "gl",
/// the GL the render ran on (backend, vendor, renderer, version), null on the CPU.
std::string stats_json(const render::RenderStats& stats, const render::GlUsed& gl,
                       const std::string& backend, int tiles, double peak_rss_mib);

} // namespace hf::tool
