#pragma once
// `hfsketch view MODEL.hf [options]`: the real-time viewer (host/viewer/), with the render
// options of `hfsketch render`.

#include <string>

#include <CLI/CLI.hpp>

#include "host/tool/render_options_cli.hpp"

namespace hf::tool {

/// The command line of `hfsketch view`, as typed (checked by run_view).
struct ViewArguments : RenderOptionArguments {
    std::string model;
    std::string screenshot;
    std::string backend = "auto";
    long long frames = 0;
    long long screenshot_every = 0;
};

/// Adds the `view` subcommand with every option (and its --help text) to `app`, filling
/// `arguments` when it is parsed.
CLI::App* add_view_command(CLI::App& app, ViewArguments& arguments);

/// Runs `hfsketch view`. Prints "hfsketch view: <why>" on standard error when it cannot
/// start. Returns the exit status: 0 closed, 1 the model has errors, no window can be opened
/// (or hfsketch was built without GLFW) or a frame failed, 2 bad options or an unreadable
/// model file.
int run_view(const ViewArguments& arguments);

} // namespace hf::tool
