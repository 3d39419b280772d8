#pragma once
// A man page (roff, section 1) written from a CLI11 command: the same descriptions, options and
// defaults as its --help.

#include <string>

#include <CLI/CLI.hpp>

namespace hf::cli {

/// The man page of `app`, a command named `name` ("hfsketch", "hfsketch render"; the page is
/// "hfsketch-render(1)"), for the project version `version`. A command with subcommands lists
/// them and refers to their pages; a subcommand refers back to its parent's page.
std::string man_page(const CLI::App& app, const std::string& name, const std::string& version);

} // namespace hf::cli
