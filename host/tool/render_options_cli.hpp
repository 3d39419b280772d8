#pragma once
// The options that `hfsketch render` and `hfsketch view` share: the struct they are typed into,
// their CLI11 definitions (with the --help text) and the checks that turn them into
// RenderOptions. Also the check that an output file can be written.

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "hf2glsl/model_info.hpp"
#include "host/render/render_options.hpp"

namespace hf::tool {

/// The shared render options as typed (checked by make_render_options).
struct RenderOptionArguments {
    std::string style = "strokes";
    std::string size = "600x600";
    std::string bbox;
    double threshold = 0.2;
    std::string lines = "contour";
    double line_width = 2;
    double crease_angle = 60;
    std::string light = "60,60,100";
    std::string sub_light = "60,-60,50";
    double variation = 10;
    std::uint32_t seed = 1;
    std::string evaluation; ///< empty: not given (glsl)
    std::string marching;   ///< empty: not given (interval marching, or lipschitz with --lipschitz)
    std::string lipschitz;  ///< empty: not given
    std::string params;
    std::string object;
    std::string view = "0,0";
    std::string perspective; ///< empty: not given (orthographic)
    double stroke_length = 8;
    std::string stroke_direction = "form";
    double hatch_angle = 45;
    std::string stroke_anchor = "surface";
    bool crosshatch = false;
    std::string colour = "0.72,0.36,0.16";
};

/// A bad option value; `message` is the whole line after "hfsketch <command>: ".
struct UsageError {
    std::string message;
};

/// Adds the shared options (--style, --size, --bbox, --threshold, --lines, --line-width,
/// --crease-angle, --light, --sub-light, --variation, --seed, --marching, --eval, --lipschitz, -a,
/// --object, --view, --perspective, --stroke-length, --stroke-direction, --stroke-anchor,
/// --crosshatch) to `command`, filling `arguments` when it is parsed.
void add_render_options(CLI::App& command, RenderOptionArguments& arguments);

/// The render options of the command line for a model with metadata `info` (its bbox and
/// parameters count where the command line gives none). Throws UsageError for a bad value;
/// only the command line is checked, so a call with `ModelInfo{}` that succeeds means every
/// later call succeeds.
render::RenderOptions make_render_options(const RenderOptionArguments& arguments,
                                          const ModelInfo& info);

/// `--backend` as typed (gpu, cpu or auto) with the evaluation of --eval: the back end, or
/// nullopt for auto (chosen once the model is known, render::choose_backend); --eval tree means
/// the cpu, --eval glsl the gpu. Throws UsageError for an unknown back end or one that does not
/// evaluate `evaluation`.
std::optional<render::Backend> parse_backend(const std::string& backend,
                                             render::Evaluation evaluation);

/// Whether `path` can be written, checked before a long render so that a typo costs no time
/// (write_file_atomically has the last word). Sets `error` to "cannot write '<path>': <why>"
/// when it cannot.
bool output_writable(const std::string& path, std::string& error);

} // namespace hf::tool
