#pragma once
// Where and when `hfsketch bench` ran: the machine and the time.

#include <string>

#include "host/context/gl_context.hpp"
#include "host/tool/json_output.hpp"

namespace hf::tool::bench {

/// The machine: CPU, cores, OS, load average and the GL of `context` (gl: GlContext::describe,
/// and its vendor, renderer and version); "unknown" for what /proc does not say.
Json machine_json(const host::GlContext& context);

/// Now in UTC, ISO 8601 to the second ("2026-12-13T10:00:00Z").
std::string utc_now();

} // namespace hf::tool::bench
