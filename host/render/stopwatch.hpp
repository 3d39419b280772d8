#pragma once
// The one timing helper of the renderers and the benchmark: milliseconds on the steady clock.

#include <chrono>

namespace hf::render {

/// The clock every pass time (RenderStats::pass_ms) and benchmark time is read from.
using Clock = std::chrono::steady_clock;

/// Milliseconds, with fractions, from `start` to now.
inline double milliseconds_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

} // namespace hf::render
