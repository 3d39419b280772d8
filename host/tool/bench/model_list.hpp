#pragma once
// Which models `hfsketch bench` measures.

#include <string>
#include <vector>

#include "host/tool/bench_command.hpp"

namespace hf::tool::bench {

/// The model files of the command line; with --corpus, every model of --models-dir and of its
/// others/ and corpus/ folders; else the paper's four test models (sphere, chair, ant and tiger)
/// in --models-dir. Throws UsageError when --corpus finds none.
std::vector<std::string> model_list(const BenchArguments& arguments);

} // namespace hf::tool::bench
