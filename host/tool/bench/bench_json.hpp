#pragma once
// The JSON file of `hfsketch bench` (--json): every run, the pass medians and the machine.

#include <string>
#include <vector>

#include "host/tool/bench/bench_rows.hpp"
#include "host/tool/bench_command.hpp"
#include "host/tool/json_output.hpp"

namespace hf::tool::bench {

/// One model's numbers: its compile, dense reference, Lipschitz search and a member per style
/// with the frames, passes, commands, CPU reference, the paper's marching and the ratios; a
/// number that is not known (no L found) is null.
Json model_json(const ModelRow& row);

/// The whole document: when it started and finished (UTC, ISO 8601), `machine` (machine_json),
/// the settings of `arguments` and model_json of each row.
Json bench_json(const std::string& started, const std::string& finished, const Json& machine,
                const BenchArguments& arguments, const std::vector<ModelRow>& rows);

} // namespace hf::tool::bench
