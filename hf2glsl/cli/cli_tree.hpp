#pragma once
// What the man pages, the completions and the help check read off a CLI11 command tree.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace hf::cli {

/// The options of `app` that --help shows (hidden ones, in the group "", left out), in the
/// order they were added, positionals included.
std::vector<const CLI::Option*> shown_options(const CLI::App& app);

/// The subcommands of `app` that --help shows, in the order they were added.
std::vector<const CLI::App*> shown_subcommands(const CLI::App& app);

/// The option's names as typed: "-o, --output", or the positional's name ("model").
std::string option_names(const CLI::Option& option);

/// Whether the option reads a value (false for flags).
bool takes_value(const CLI::Option& option);

} // namespace hf::cli
