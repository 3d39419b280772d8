#pragma once
// A bash completion script written from a CLI11 command tree: subcommand names, each command's
// options, and file names for option values and positionals.

#include <string>

#include <CLI/CLI.hpp>

namespace hf::cli {

/// The completion script for the program `program` whose command line is `app`: defines the
/// function _<program> and registers it with `complete`.
std::string bash_completion(const CLI::App& app, const std::string& program);

} // namespace hf::cli
