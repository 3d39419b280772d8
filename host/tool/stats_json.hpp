#pragma once
// The --stats line of `hfsketch render`.

#include <string>

#include "host/render/image.hpp"

namespace hf::tool {

/// One JSON object on one line (no newline): `backend` (as typed: gpu or cpu), the counters of
/// `result.stats`, "ms" with each pass's milliseconds in pass order, and "gl", the GL the
/// render ran on (backend, vendor, renderer, version), null on the CPU.
std::string stats_json(const render::RenderResult& result, const std::string& backend);

} // namespace hf::tool
