#pragma once
// Which models `hfsketch bench` measures.

#include <string>
#include <vector>

#include "host/tool/bench_command.hpp"

namespace hf::tool::bench {

/// The model files of the command line; without any, the paper's four test models (sphere,
/// chair, ant and tiger) in --models-dir.
std::vector<std::string> model_list(const BenchArguments& arguments);

} // namespace hf::tool::bench
