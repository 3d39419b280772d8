#include "host/tool/view_command.hpp"

#include <iostream>
#include <optional>

#ifdef HFSKETCH_HAVE_GLFW
#include "host/viewer/viewer.hpp"
#endif

namespace hf::tool {

namespace {

/// Exit statuses of `hfsketch view`.
constexpr int k_exit_failed = 1;
constexpr int k_exit_usage = 2;

int fail(const std::string& message, int status) {
    std::cerr << "hfsketch view: " << message << "\n";
    return status;
}

/// The screenshot file of frame 1: `pattern` with its first "%d" replaced by 1.
std::string first_screenshot(const std::string& pattern) {
    const std::size_t at = pattern.find("%d");
    return at == std::string::npos ? pattern : pattern.substr(0, at) + "1" + pattern.substr(at + 2);
}

} // namespace

CLI::App* add_view_command(CLI::App& app, ViewArguments& arguments) {
    CLI::App* view = app.add_subcommand(
        "view", "Show a HyperFun model in a window, redrawn as the camera, the style or the model "
                "file changes (README.md, 'The viewer', lists the keys and mouse actions)");
    view->add_option("model", arguments.model,
                     "HyperFun model file (.hf), reloaded when it changes")
        ->required();
    add_render_options(*view, arguments);
    view->add_option("--backend", arguments.backend,
                     "gpu (the GPU renderer in the window's GL), cpu (the CPU reference on every "
                     "core, each picture uploaded: no shader compile, for a model too large for a "
                     "software rasteriser) or auto: the gpu, but the cpu where the window's GL is "
                     "a software rasteriser (llvmpipe) and the model's GLSL is over 256 KiB; "
                     "--eval tree means the cpu, --eval glsl the gpu")
        ->capture_default_str();
    view->add_option("--screenshot", arguments.screenshot,
                     "PNG file for screenshots (the last of --frames, every --screenshot-every, "
                     "the C and F12 keys); '%d' in the name is replaced by the frame number; "
                     "default for the keys: hfsketch_view_%d.png");
    view->add_option("--frames", arguments.frames,
                     "Draw this many frames (hot reload active), write the last to --screenshot "
                     "and exit; 0: run until the window is closed")
        ->capture_default_str();
    view->add_option("--screenshot-every", arguments.screenshot_every,
                     "Also write every K-th frame to --screenshot; with --frames or this, every "
                     "frame is drawn without waiting for input")
        ->capture_default_str();
    view->footer("Exit status: 0 closed (Esc, Q, the close button, SIGINT or SIGTERM) or the "
                 "frames were drawn, 1 the model has errors at start (or no tape, with --eval "
                 "tape), no window can be opened "
                 "or a frame failed, 2 bad options or an unreadable model file. Later errors "
                 "of the model file are printed and the last good model stays on screen.");
    return view;
}

int run_view(const ViewArguments& arguments) {
    std::optional<render::Backend> backend;
    try {
        // Every option that does not depend on the model, before any work.
        backend = parse_backend(arguments.backend,
                                make_render_options(arguments, ModelInfo{}).evaluation);
    } catch (const UsageError& e) {
        return fail(e.message, k_exit_usage);
    }
    if (arguments.frames < 0) {
        return fail("bad --frames: expected a number of frames of at least 0", k_exit_usage);
    }
    if (arguments.screenshot_every < 0) {
        return fail("bad --screenshot-every: expected a number of frames of at least 0",
                    k_exit_usage);
    }
    if (arguments.screenshot_every > 0 && arguments.screenshot.empty()) {
        return fail("--screenshot-every needs --screenshot FILE", k_exit_usage);
    }
    std::string error;
    if (!arguments.screenshot.empty() &&
        !output_writable(first_screenshot(arguments.screenshot), error)) {
        return fail(error, k_exit_failed);
    }
#ifdef HFSKETCH_HAVE_GLFW
    viewer::ViewerSettings settings;
    settings.model_path = arguments.model;
    settings.compile.object = arguments.object;
    settings.model_options = [&arguments](const ModelInfo& info) {
        return make_render_options(arguments, info);
    };
    settings.backend = backend;
    settings.screenshot = arguments.screenshot;
    settings.frames = arguments.frames;
    settings.screenshot_every = arguments.screenshot_every;
    return viewer::run_viewer(settings);
#else
    return fail("this hfsketch was built without a window system: install libglfw3-dev and "
                "configure again",
                k_exit_failed);
#endif
}

} // namespace hf::tool
