#pragma once
// Timing a whole command (`hfsketch render ...`) as a user runs it, with the drivers' shader
// caches off or on.

#include <string>
#include <vector>

namespace hf::tool::bench {

/// Switches the drivers' on-disk shader caches (Mesa, NVIDIA) off in this process, so that
/// compile times are those of a first run.
void switch_shader_caches_off();

/// Wall-clock milliseconds of the command `argv` (output to /dev/null), with the drivers'
/// shader caches off when `cold`, else on; throws BenchFailure when it cannot run or exits
/// non-zero.
double time_command(const std::vector<std::string>& argv, bool cold);

} // namespace hf::tool::bench
