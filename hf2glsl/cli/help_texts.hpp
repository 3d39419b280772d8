#pragma once
// The check that every option and subcommand says what it does.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace hf::cli {

/// One line per option or subcommand of `app` (named `name`), its subcommands included, that
/// has no help text: "hfsketch render: option --foo has no help text", "hfsketch: subcommand
/// bar has no help text". Hidden options count too. Empty when everything is described.
std::vector<std::string> missing_help_texts(const CLI::App& app, const std::string& name);

} // namespace hf::cli
