#include "host/tool/render_options_cli.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <unistd.h>
#include <vector>

#include "host/render/renderer.hpp"

namespace hf::tool {

namespace {

using render::Style;

/// One value of an option that takes names, and its name.
template <class T> struct Named {
    const char* name;
    T value;
};

constexpr Named<Style> k_styles[] = {
    {"shaded", Style::Shaded},
    {"silhouette", Style::Silhouette},
    {"dither8", Style::Dither8},
    {"dither4", Style::Dither4},
    {"random", Style::Random},
    {"strokes", Style::Strokes},
    {"colour-pencil", Style::ColourPencil},
    {"watercolour", Style::Watercolour},
    {"brush", Style::Brush},
};

constexpr Named<render::Marching> k_marchings[] = {
    {"interval", render::Marching::Interval},
    {"lipschitz", render::Marching::Lipschitz},
    {"dense", render::Marching::Dense},
};

constexpr Named<render::Evaluation> k_evaluations[] = {
    {"glsl", render::Evaluation::Glsl},
    {"tape", render::Evaluation::Tape},
    {"tree", render::Evaluation::Tree},
};

/// The value named `text` in `table`; throws a UsageError naming every choice otherwise.
template <class T, std::size_t N>
T parse_named(const Named<T> (&table)[N], const char* option, const std::string& text) {
    std::string names;
    for (const Named<T>& entry : table) {
        if (text == entry.name) {
            return entry.value;
        }
        names += names.empty() ? entry.name : std::string(", ") + entry.name;
    }
    throw UsageError{std::string("unknown ") + option + " '" + text + "' (one of " + names + ")"};
}

/// A finite number, the whole of `text`; nullopt otherwise.
std::optional<double> parse_number(const std::string& text) {
    if (text.empty()) {
        return std::nullopt;
    }
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

/// Exactly `count` comma-separated numbers for option `option` (written as `form`).
std::vector<double> parse_numbers(const std::string& option, const std::string& text,
                                  std::size_t count, const char* form) {
    std::string error;
    std::optional<std::vector<double>> numbers = parse_number_list(text, error);
    if (!numbers || numbers->size() != count) {
        throw UsageError{"bad " + option + " '" + text + "': expected " + form};
    }
    return *numbers;
}

std::array<double, 3> parse_point(const std::string& option, const std::string& text) {
    const std::vector<double> numbers = parse_numbers(option, text, 3, "X,Y,Z");
    return {numbers[0], numbers[1], numbers[2]};
}

/// "R,G,B" with each channel from 0 to 1, or "#rrggbb".
std::array<double, 3> parse_colour(const std::string& text) {
    if (text.size() == 7 && text[0] == '#' &&
        text.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos) {
        std::array<double, 3> colour{};
        for (std::size_t c = 0; c < 3; ++c) {
            colour[c] = std::stoi(text.substr(1 + 2 * c, 2), nullptr, 16) / 255.0;
        }
        return colour;
    }
    const std::vector<double> numbers = parse_numbers("--colour", text, 3, "R,G,B or #rrggbb");
    for (const double channel : numbers) {
        if (channel < 0 || channel > 1) {
            throw UsageError{"bad --colour '" + text + "': each of R,G,B is from 0 to 1"};
        }
    }
    return {numbers[0], numbers[1], numbers[2]};
}

Style parse_style(const std::string& text) { return parse_named(k_styles, "--style", text); }

render::Marching parse_marching(const std::string& text) {
    return parse_named(k_marchings, "--marching", text);
}

render::Lines parse_lines(const std::string& text) {
    if (text == "paper") {
        return render::Lines::Paper;
    }
    if (text == "contour") {
        return render::Lines::Contour;
    }
    throw UsageError{"unknown --lines '" + text + "' (one of paper, contour)"};
}

/// "WxH" as positive integers, checked against the project's size limit.
void parse_size(const std::string& text, render::RenderOptions& options) {
    const std::size_t x = text.find_first_of("xX");
    const std::optional<double> width =
        x == std::string::npos ? std::nullopt : parse_number(text.substr(0, x));
    const std::optional<double> height =
        x == std::string::npos ? std::nullopt : parse_number(text.substr(x + 1));
    if (!width || !height || *width != std::floor(*width) || *height != std::floor(*height) ||
        std::abs(*width) > 1e9 || std::abs(*height) > 1e9) {
        throw UsageError{"bad --size '" + text +
                         "': expected WIDTHxHEIGHT in pixels, e.g. 600x600"};
    }
    options.width = static_cast<int>(*width);
    options.height = static_cast<int>(*height);
    std::string error;
    if (!render::check_image_size(options, error)) {
        throw UsageError{"bad --size '" + text + "': " + error};
    }
}

/// A number of option `option` given as text (empty: not given), which must be positive.
std::optional<double> parse_positive(const std::string& option, const std::string& text) {
    if (text.empty()) {
        return std::nullopt;
    }
    const std::optional<double> value = parse_number(text);
    if (!value || *value <= 0) {
        throw UsageError{"bad " + option + " '" + text + "': expected a positive number"};
    }
    return value;
}

} // namespace

void add_render_options(CLI::App& command, RenderOptionArguments& arguments) {
    command
        .add_option(
            "--style", arguments.style,
            "shaded (Lambert shading), silhouette (outline only), dither8 / dither4 "
            "(ordered dithering over 8x8 / 4x4 mega-pixels), random (randomly "
            "perturbed 8x8 dithering), strokes (pencil strokes per 8x8 mega-pixel); in colour: "
            "colour-pencil (layered strokes in the surface's colour over a paper grain), "
            "watercolour (washes with wet edges and granulation), brush (wide tapered "
            "strokes)")
        ->capture_default_str();
    command
        .add_option("--size", arguments.size,
                    "Image size WIDTHxHEIGHT in pixels, 1 to 16384 per side")
        ->capture_default_str();
    command.add_option("--bbox", arguments.bbox,
                       "Box the camera frames and rays are clipped to: 1 number v ([-v,v]^3), 2 "
                       "([v1,v2] per axis), 3 (half-extents) or 6 (xmin,ymin,zmin,xmax,ymax,zmax); "
                       "default: the model's '-- bbox:' comment, else 10");
    command
        .add_option("--threshold", arguments.threshold,
                    "Silhouette where |cos(normal, view)| is below this (0..1)")
        ->capture_default_str();
    command
        .add_option("--lines", arguments.lines,
                    "paper (silhouette where |cos(normal, view)| < --threshold, the paper's) or "
                    "contour (contours and creases found between neighbouring pixels, drawn "
                    "--line-width pixels wide)")
        ->capture_default_str();
    command
        .add_option("--line-width", arguments.line_width,
                    "Width of contour and crease lines in pixels, 1 to 16 (--lines contour)")
        ->capture_default_str();
    command
        .add_option("--crease-angle", arguments.crease_angle,
                    "Crease line where the normals of neighbouring pixels differ by more than "
                    "this many degrees, 0 to 180; 180: no creases (--lines contour)")
        ->capture_default_str();
    command
        .add_option("--light", arguments.light,
                    "Main point light X,Y,Z in the view frame around the bbox centre (x "
                    "right, y up, z towards the viewer)")
        ->capture_default_str();
    command
        .add_option("--sub-light", arguments.sub_light,
                    "Sub light X,Y,Z (lifts what the main light leaves dark), or 'none'")
        ->capture_default_str();
    command
        .add_option("--colour", arguments.colour,
                    "Colour R,G,B (each 0 to 1) or #rrggbb of the surface in the colour styles "
                    "where the model has no attribute array s (a model with s is drawn in its "
                    "own colours)")
        ->capture_default_str();
    command
        .add_option("--variation", arguments.variation, "Random dithering range R (style random)")
        ->capture_default_str();
    command
        .add_option("--seed", arguments.seed,
                    "Seed of the random dithering and of the extra strokes' offsets")
        ->capture_default_str();
    command.add_option("--marching", arguments.marching,
                       "How rays find the surface: interval (default: interval arithmetic over "
                       "the grid of D/4096 steps, no Lipschitz value needed), lipschitz (the "
                       "paper's step |f|/L; --lipschitz gives L) or dense (f at every grid "
                       "point: the slow reference)");
    command.add_option("--eval", arguments.evaluation,
                       "How the field is evaluated. --backend gpu: glsl (default: the model "
                       "transpiled to a GLSL function, compiled per model) or tape (the model "
                       "lowered to a tape that one interpreter shader runs, pruned per tile: no "
                       "compile per model, but slower frames on llvmpipe). --backend cpu: tape "
                       "(the tape's evaluators, the marching on tapes pruned per 16-pixel tile) "
                       "or tree (the tree evaluator); default: whichever evaluates the model's "
                       "points faster (timed on 64 points; the same picture either way), the "
                       "tree for a model without a tape. A model the tape cannot express is "
                       "refused with --eval tape");
    command.add_option("--lipschitz", arguments.lipschitz,
                       "March with the paper's step |f| / L (a larger L: smaller, safer steps); "
                       "implies --marching lipschitz");
    command.add_option("-a,--params", arguments.params,
                       "Parameters a[1],a[2],... as 'p1,p2,...'; default: the model's "
                       "'-- params:' comment, else all 0");
    command.add_option("--object", arguments.object,
                       "Object to render (default: 'my_model', else the first object of the file)");
    command
        .add_option("--view", arguments.view,
                    "Camera orbit AZ,EL in degrees around the bbox centre; 0,0 looks along -z")
        ->capture_default_str();
    command.add_option("--perspective", arguments.perspective,
                       "Perspective camera with this vertical field of view in degrees (0..180); "
                       "default: orthographic, as the paper");
    command
        .add_option(
            "--stroke-length", arguments.stroke_length,
            "Length of a pencil stroke in pixels (styles strokes and colour-pencil; a brush "
            "stroke is 1.5 times as long)")
        ->capture_default_str();
    command
        .add_option("--stroke-direction", arguments.stroke_direction,
                    "paper (s = v x grad f, the paper's) or form (s, turned towards the hatch "
                    "angle where the surface faces the viewer; style strokes)")
        ->capture_default_str();
    command
        .add_option("--hatch-angle", arguments.hatch_angle,
                    "Screen angle of the strokes where the surface faces the viewer, in degrees "
                    "anticlockwise from the image's x axis (--stroke-direction form)")
        ->capture_default_str();
    command
        .add_option("--stroke-anchor", arguments.stroke_anchor,
                    "screen (strokes at the block centre, offsets from the block, the paper's) "
                    "or surface (strokes on particles fixed in object space, owned by the block "
                    "they land in, so they move with the model; style strokes)")
        ->capture_default_str();
    command.add_flag(
        "--crosshatch", arguments.crosshatch,
        "Two strokes across the three of the darkest blocks (styles strokes and brush; "
        "colour-pencil always has them)");
}

render::RenderOptions make_render_options(const RenderOptionArguments& arguments,
                                          const ModelInfo& info) {
    render::RenderOptions options;
    options.style = parse_style(arguments.style);
    parse_size(arguments.size, options);
    options.bbox = info.bbox.value_or(Bbox{});
    if (!arguments.bbox.empty()) {
        std::string error;
        std::optional<Bbox> bbox = parse_bbox(arguments.bbox, error);
        if (!bbox) {
            throw UsageError{"bad --bbox '" + arguments.bbox + "': " + error};
        }
        options.bbox = *bbox;
    }
    if (!(arguments.threshold >= 0 && arguments.threshold <= 1)) {
        throw UsageError{"bad --threshold: expected a number from 0 to 1"};
    }
    options.threshold = arguments.threshold;
    options.lines = parse_lines(arguments.lines);
    if (!(arguments.line_width >= 1 && arguments.line_width <= 16)) {
        throw UsageError{"bad --line-width: expected a number of pixels from 1 to 16"};
    }
    options.line_width = arguments.line_width;
    if (!(arguments.crease_angle >= 0 && arguments.crease_angle <= 180)) {
        throw UsageError{"bad --crease-angle: expected a number of degrees from 0 to 180"};
    }
    options.crease_angle = arguments.crease_angle;
    options.light = parse_point("--light", arguments.light);
    if (arguments.sub_light == "none") {
        options.sub_light.reset();
    } else {
        options.sub_light = parse_point("--sub-light", arguments.sub_light);
    }
    options.colour = parse_colour(arguments.colour);
    if (!(arguments.variation >= 0)) {
        throw UsageError{"bad --variation: expected a number of at least 0"};
    }
    options.variation = arguments.variation;
    options.seed = arguments.seed;
    if (!arguments.marching.empty()) {
        options.marching = parse_marching(arguments.marching);
    }
    if (!arguments.evaluation.empty()) {
        options.evaluation = parse_named(k_evaluations, "--eval", arguments.evaluation);
    }
    if (const std::optional<double> lipschitz =
            parse_positive("--lipschitz", arguments.lipschitz)) {
        if (!arguments.marching.empty() && options.marching != render::Marching::Lipschitz) {
            throw UsageError{"--lipschitz needs --marching lipschitz (or no --marching)"};
        }
        options.marching = render::Marching::Lipschitz;
        options.lipschitz = *lipschitz;
    } else if (options.marching == render::Marching::Lipschitz) {
        throw UsageError{"--marching lipschitz needs --lipschitz L"};
    }
    const std::vector<double> view = parse_numbers("--view", arguments.view, 2, "AZ,EL");
    options.azimuth = view[0];
    options.elevation = view[1];
    if (const std::optional<double> fov = parse_positive("--perspective", arguments.perspective)) {
        if (*fov >= 180) {
            throw UsageError{"bad --perspective '" + arguments.perspective +
                             "': expected a field of view between 0 and 180 degrees"};
        }
        options.perspective_fov = *fov;
    }
    if (!(arguments.stroke_length > 0)) {
        throw UsageError{"bad --stroke-length: expected a positive number of pixels"};
    }
    options.stroke_length = arguments.stroke_length;
    if (arguments.stroke_direction == "paper" || arguments.stroke_direction == "form") {
        options.stroke_direction = arguments.stroke_direction == "paper"
                                       ? render::StrokeDirection::Paper
                                       : render::StrokeDirection::Form;
    } else {
        throw UsageError{"unknown --stroke-direction '" + arguments.stroke_direction +
                         "' (paper or form)"};
    }
    if (!std::isfinite(arguments.hatch_angle)) {
        throw UsageError{"bad --hatch-angle: expected a finite number of degrees"};
    }
    options.hatch_angle = arguments.hatch_angle;
    if (arguments.stroke_anchor == "screen" || arguments.stroke_anchor == "surface") {
        options.stroke_anchor = arguments.stroke_anchor == "screen" ? render::StrokeAnchor::Screen
                                                                    : render::StrokeAnchor::Surface;
    } else {
        throw UsageError{"unknown --stroke-anchor '" + arguments.stroke_anchor +
                         "' (screen or surface)"};
    }
    options.crosshatch = arguments.crosshatch;
    options.params = info.params.value_or(std::vector<double>{});
    if (!arguments.params.empty()) {
        std::string error;
        std::optional<std::vector<double>> params = parse_number_list(arguments.params, error);
        if (!params) {
            throw UsageError{"bad -a '" + arguments.params + "': " + error};
        }
        options.params = *params;
    }
    return options;
}

bool output_writable(const std::string& path, std::string& error) {
    namespace fs = std::filesystem;
    std::error_code code;
    const fs::path target(path);
    const fs::file_status status = fs::status(target, code);
    if (fs::is_directory(status)) {
        error = "cannot write '" + path + "': it is a folder";
        return false;
    }
    if (fs::exists(status) && !fs::is_regular_file(status)) {
        // A device or pipe is written in place (write_file_atomically).
        if (::access(path.c_str(), W_OK) != 0) {
            error = "cannot write '" + path + "': permission denied";
            return false;
        }
        return true;
    }
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    if (!fs::is_directory(folder, code)) {
        error = "cannot write '" + path + "': the folder '" + folder.string() + "' does not exist";
        return false;
    }
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        error = "cannot write '" + path + "': the folder '" + folder.string() + "' is not writable";
        return false;
    }
    return true;
}

std::optional<render::Backend> parse_backend(const std::string& backend,
                                             render::Evaluation evaluation) {
    if (backend != "gpu" && backend != "cpu" && backend != "auto") {
        throw UsageError{"unknown --backend '" + backend + "' (gpu, cpu or auto)"};
    }
    if (backend == "auto") {
        return evaluation == render::Evaluation::Tree   ? std::optional(render::Backend::Cpu)
               : evaluation == render::Evaluation::Glsl ? std::optional(render::Backend::Gpu)
                                                        : std::nullopt;
    }
    if (backend == "gpu" && evaluation == render::Evaluation::Tree) {
        throw UsageError{"--eval tree needs --backend cpu (the gpu back end evaluates glsl or "
                         "tape)"};
    }
    if (backend == "cpu" && evaluation == render::Evaluation::Glsl) {
        throw UsageError{"--eval glsl needs --backend gpu (the cpu back end evaluates tape or "
                         "tree)"};
    }
    return backend == "gpu" ? render::Backend::Gpu : render::Backend::Cpu;
}

} // namespace hf::tool
