#pragma once
// The hidden --generate-docs option through which the build writes each program's man pages
// and bash completion from the program's own command line, so they cannot drift from --help.

#include <string>

#include <CLI/CLI.hpp>

namespace hf::cli {

/// Adds the hidden option `--generate-docs KIND` to `app`, the command line of `program`. When
/// given, the program prints instead of running: KIND `man` prints its man page, `man:<sub>` the
/// page of subcommand <sub>, `bash-completion` its completion script, and `check-help` nothing
/// when every option has a help text, else the missing ones (help_texts.hpp) on stderr. Parsing
/// then throws CLI::Success, or CLI::RuntimeError(1) when help texts are missing, or
/// CLI::ValidationError for another KIND. Add it after every option and subcommand.
void add_docs_option(CLI::App& app, const std::string& program);

} // namespace hf::cli
