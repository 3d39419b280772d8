#pragma once
// `hfsketch render MODEL.hf -o OUT.png [options]`: one picture of a model, headless.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace hf::tool {

/// The command line of `hfsketch render`, as typed (parsed and checked by run_render).
struct RenderArguments {
    std::string model;
    std::string output;
    std::string svg;
    std::string style = "strokes";
    std::string size = "600x600";
    std::string bbox;
    double threshold = 0.2;
    std::string light = "60,60,100";
    std::string sub_light = "60,-60,50";
    double variation = 10;
    std::uint32_t seed = 1;
    std::string lipschitz; ///< empty: not given (adaptive marching)
    std::string params;
    std::string object;
    std::string view = "0,0";
    std::string perspective; ///< empty: not given (orthographic)
    std::string backend = "gpu";
    std::string gl = "egl";
    double stroke_length = 8;
    bool stats = false;
};

/// Adds the `render` subcommand with every option (and its --help text) to `app`, filling
/// `arguments` when it is parsed.
CLI::App* add_render_command(CLI::App& app, RenderArguments& arguments);

/// Runs `hfsketch render`. Prints one line "hfsketch render: <why>" on standard error (or the
/// model's diagnostics) when it fails and writes no file then. Returns the exit status: 0
/// written, 1 the model has errors or the render or a write failed, 2 bad options or an
/// unreadable model file.
int run_render(const RenderArguments& arguments);

} // namespace hf::tool
