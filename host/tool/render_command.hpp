#pragma once
// `hfsketch render MODEL.hf -o OUT.png [options]`: one picture of a model, headless.

#include <string>

#include <CLI/CLI.hpp>

#include "host/render/tiled_render.hpp"
#include "host/tool/render_options_cli.hpp"

namespace hf::tool {

/// The command line of `hfsketch render`, as typed (parsed and checked by run_render): the
/// render options it shares with `hfsketch view`, and its own.
struct RenderArguments : RenderOptionArguments {
    std::string model;
    std::string output;
    std::string svg;
    std::string backend = "auto";
    std::string gl = "egl";
    /// --gl-device as typed: empty (not given), "list" or a device number.
    std::string gl_device;
    bool stats = false;
    bool verbose = false;
    /// Frames of a turntable; 0: one picture.
    int turntable = 0;
    /// --frames FIRST-LAST as typed: empty (every frame of the turntable).
    std::string frames;
    /// No progress line on standard error.
    bool quiet = false;
    /// Side of the tiles a picture is drawn in (render_tiled), pixels.
    int tile_size = render::k_default_tile_size;
};

/// Adds the `render` subcommand with every option (and its --help text) to `app`, filling
/// `arguments` when it is parsed.
CLI::App* add_render_command(CLI::App& app, RenderArguments& arguments);

/// The file of frame `frame` of a turntable of `frames` frames written to `path`: NAME_00.png
/// for NAME.png (two digits, three from 101 frames on), the extension kept.
std::string turntable_path(const std::string& path, int frame, int frames);

/// Runs `hfsketch render`. Prints one line "hfsketch render: <why>" on standard error (or the
/// model's diagnostics) when it fails and writes no file then; with `--gl-device list`, prints
/// the EGL devices on standard output instead of rendering. When standard error is a terminal
/// and not --quiet, a turntable, or a picture that takes over a second, shows a progress line
/// there (progress_line.hpp). Returns the exit status: 0 written
/// (or listed), 1 the model has errors or the render or a write failed, 2 bad options or an
/// unreadable model file.
int run_render(const RenderArguments& arguments);

} // namespace hf::tool
