#pragma once
// The process's memory high-water mark, for --stats and the benchmark.

namespace hf::tool {

/// Peak resident set size of this process so far, in MiB (getrusage's ru_maxrss); 0 when the
/// system does not tell.
double peak_rss_mib();

} // namespace hf::tool
