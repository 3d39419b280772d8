#include "host/tool/render_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <unistd.h>

#include "hf2glsl/atomic_write.hpp"
#include "hf2glsl/compile.hpp"
#include "host/render/backend_choice.hpp"
#include "host/render/png_rows.hpp"
#include "host/render/renderer.hpp"
#include "host/render/svg.hpp"
#include "host/tool/frame_range.hpp"
#include "host/tool/gl_device_cli.hpp"
#include "host/tool/peak_memory.hpp"
#include "host/tool/progress_line.hpp"
#include "host/tool/stats_json.hpp"
#include "host/tool/ticker.hpp"

namespace hf::tool {

namespace {

/// Exit statuses of `hfsketch render`.
constexpr int k_exit_failed = 1;
constexpr int k_exit_usage = 2;

/// Most frames --turntable takes.
constexpr int k_max_turntable_frames = 1000;

int fail(const std::string& message, int status) {
    std::cerr << "hfsketch render: " << message << "\n";
    return status;
}

/// How often the progress line's time is brought up to date while a frame renders.
constexpr std::chrono::milliseconds k_progress_period{200};

/// The first frame's word on its GL: the software fallback warning, and with --verbose the GL.
void say_gl(const render::GlUsed& gl, bool verbose, ProgressLine& progress) {
    if (!gl.software_fallback.empty()) {
        progress.message("hfsketch render: warning: " + gl.software_fallback);
    }
    if (verbose) {
        progress.message("hfsketch render: " + (gl.backend.empty()
                                                    ? std::string("the CPU reference, no GL")
                                                    : gl.backend + ": " + gl.vendor + ", " +
                                                          gl.renderer + ", OpenGL " + gl.version));
    }
}

double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

std::string turntable_path(const std::string& path, int frame, int frames) {
    const std::filesystem::path file(path);
    char number[16];
    std::snprintf(number, sizeof number, frames > 100 ? "_%03d" : "_%02d", frame);
    std::filesystem::path name = file.stem();
    name += number;
    name += file.extension();
    return (file.parent_path() / name).string();
}

CLI::App* add_render_command(CLI::App& app, RenderArguments& arguments) {
    CLI::App* render = app.add_subcommand(
        "render", "Render a HyperFun model to an 8-bit grey PNG, headless (docs/rendering.md)");
    // Required unless --gl-device list: checked by run_render.
    render->add_option("model", arguments.model, "HyperFun model file (.hf); required");
    render->add_option(
        "-o,--output", arguments.output,
        "PNG file to write (atomically: nothing half-written is left on failure); required");
    add_render_options(*render, arguments);
    render
        ->add_option("--backend", arguments.backend,
                     "gpu (OpenGL 4.5 shaders), cpu (the reference renderer on every core: the "
                     "tape or the tree evaluator, --eval) or auto: the gpu, but the cpu where the "
                     "GL is a software rasteriser (llvmpipe) and the model's GLSL is over 256 KiB "
                     "(minutes of shader compile there); --eval tree means the cpu, --eval glsl "
                     "the gpu; --verbose says which and why")
        ->capture_default_str();
    render
        ->add_option("--gl", arguments.gl,
                     "Headless GL context of the gpu back end: egl (a GPU device first, else "
                     "Mesa's surfaceless platform, llvmpipe on a machine without a Mesa GPU "
                     "driver) or osmesa (Mesa's software rasteriser)")
        ->capture_default_str();
    add_gl_device_option(*render, arguments.gl_device);
    render->add_option(
        "--svg", arguments.svg,
        "Also write the strokes and the silhouette outline as SVG to this file (style "
        "watercolour: the picture embedded as a PNG under them)");
    render->add_option("--turntable", arguments.turntable,
                       "Render N frames instead of one, the camera's azimuth turned by 360/N "
                       "degrees from each frame to the next starting at --view, written as "
                       "NAME_00.png, NAME_01.png, ... for -o NAME.png (and NAME_00.svg, ... for "
                       "--svg); 1 to 1000");
    render->add_option("--frames", arguments.frames,
                       "With --turntable N: render only frames FIRST-LAST of the N, counted from "
                       "0 as the file names (0-9: NAME_00.png to NAME_09.png), with the same "
                       "names and pictures as the whole run, to split a turntable across "
                       "processes or machines");
    render
        ->add_option("--tile-size", arguments.tile_size,
                     "Draw the picture in tiles of N x N pixels (" +
                         std::to_string(render::k_min_tile_size) +
                         " or more), one after another, and write the PNG as they come: memory "
                         "follows the tile size, not the picture's, and the picture is the same "
                         "for every tile size")
        ->capture_default_str();
    render->add_flag("--quiet", arguments.quiet,
                     "No progress line (otherwise shown on standard error when it is a "
                     "terminal, for every turntable and a picture that takes over a second)");
    render->add_flag("--stats", arguments.stats,
                     "Print one JSON line on standard error: pixels, hits, mean_steps, max_steps, "
                     "field_evaluations, interval_evaluations, cut_short (pixel rays the GL "
                     "driver ended early), pixel_draws (draws of the pixel pass, more where rays "
                     "cut short are continued), tiles (how many the picture was drawn in), "
                     "evaluation (glsl or tape; with tape also tape_instructions and "
                     "tile_tape_instructions_mean, what a tile's rays evaluate), peak_rss_mib (the "
                     "most memory the process held, MiB), the milliseconds "
                     "of each pass (ms) and the GL it ran on (gl: backend, vendor, renderer, "
                     "version; null on the cpu)");
    render->add_flag("--verbose", arguments.verbose,
                     "Say on standard error which GL renders: how the context was made, the GL "
                     "vendor, renderer and version");
    render->footer("Exit status: 0 written, 1 the model has errors (printed as file:line:col: "
                   "error: ...) or the render or a write failed, 2 bad options or an unreadable "
                   "model file.");
    return render;
}

int run_render(const RenderArguments& arguments) {
    if (arguments.gl != "egl" && arguments.gl != "osmesa") {
        return fail("unknown --gl '" + arguments.gl + "' (egl or osmesa)", k_exit_usage);
    }
    // With auto: nullopt until the model's GLSL is known, unless --eval decides.
    std::optional<render::Backend> backend;
    render::GlChoice gl(arguments.gl == "egl" ? render::GlApi::Egl : render::GlApi::Osmesa);
    try {
        const GlDeviceChoice device = parse_gl_device(arguments.gl_device);
        if (device.list) {
            std::string error;
            return print_gl_devices(std::cout, error) ? 0 : fail(error, k_exit_failed);
        }
        if (device.device && gl.api != render::GlApi::Egl) {
            return fail("--gl-device needs --gl egl", k_exit_usage);
        }
        gl.egl_device = device.device;
        if (arguments.model.empty() || arguments.output.empty()) {
            return fail(std::string(arguments.model.empty() ? "a model file" : "-o OUT.png") +
                            " is required (or --gl-device list)",
                        k_exit_usage);
        }
        // Every option that does not depend on the model, before any work.
        backend = parse_backend(arguments.backend,
                                make_render_options(arguments, ModelInfo{}).evaluation);
    } catch (const UsageError& e) {
        return fail(e.message, k_exit_usage);
    }
    if (arguments.tile_size < render::k_min_tile_size) {
        return fail("bad --tile-size: expected at least " +
                        std::to_string(render::k_min_tile_size) + " pixels",
                    k_exit_usage);
    }
    if (arguments.turntable < 0 || arguments.turntable > k_max_turntable_frames) {
        return fail("bad --turntable: expected 1 to " + std::to_string(k_max_turntable_frames) +
                        " frames",
                    k_exit_usage);
    }
    std::string error;
    const std::optional<FrameRange> range =
        parse_frame_range(arguments.frames, arguments.turntable, error);
    if (!range) {
        return fail(error, k_exit_usage);
    }
    // The files of every frame: -o and --svg themselves without --turntable.
    auto frame_path = [&](const std::string& path, int frame) {
        return arguments.turntable == 0 || path.empty()
                   ? path
                   : turntable_path(path, frame, arguments.turntable);
    };
    for (int frame = range->first; frame <= range->last; ++frame) {
        for (const std::string* path : {&arguments.output, &arguments.svg}) {
            if (!path->empty() && !output_writable(frame_path(*path, frame), error)) {
                return fail(error, k_exit_failed);
            }
        }
    }

    const std::optional<SourceFile> source = read_source_file(arguments.model, error);
    if (!source) {
        return fail(error, k_exit_usage);
    }
    CompileOptions compile_options;
    compile_options.object = arguments.object;
    compile_options.emit_glsl = backend != render::Backend::Cpu;
    // With auto the GLSL is checked once the gpu is chosen: glslang takes 0.5 s over the
    // corpus's text model, which then goes to the cpu.
    compile_options.validate_glsl = backend.has_value();
    CompileResult model = compile(*source, compile_options);
    std::string backend_reason;
    bool backend_probed = false;
    if (!backend && model.ok) {
        render::BackendChoice choice = render::choose_backend(model, gl);
        backend = choice.backend;
        backend_reason = std::move(choice.reason);
        backend_probed = choice.probed;
        if (*backend == render::Backend::Gpu) {
            validate_compiled_glsl(model);
        }
    }
    std::cerr << format_diagnostics(*source, model.diagnostics);
    if (!model.ok) {
        return k_exit_failed;
    }
    const render::RenderOptions first = make_render_options(arguments, model.info);

    ProgressSettings progress_settings;
    progress_settings.terminal = ::isatty(STDERR_FILENO) == 1;
    progress_settings.quiet = arguments.quiet;
    progress_settings.from_start = arguments.turntable > 0;
    ProgressLine progress(std::cerr, "hfsketch render: ", range->count(), progress_settings,
                          steady_seconds);
    // Declared after the line it draws, so it stops first; no thread where nothing is shown.
    std::optional<Ticker> ticker;
    if (progress_settings.terminal && !progress_settings.quiet) {
        ticker.emplace([&progress] { progress.update(); }, k_progress_period);
    }
    progress.update();
    auto failed = [&progress](const std::string& message) {
        progress.clear();
        return fail(message, k_exit_failed);
    };
    for (int frame = range->first; frame <= range->last; ++frame) {
        render::RenderOptions options = first;
        options.azimuth = first.azimuth + 360.0 * frame / range->total;
        const std::string output = frame_path(arguments.output, frame);
        const std::string svg = frame_path(arguments.svg, frame);
        // The PNG is written as the bands of tiles come, into a temporary renamed over the
        // output at the end; a failure removes it.
        std::optional<AtomicFile> png_file = AtomicFile::open(output, error);
        if (!png_file) {
            return failed(error);
        }
        std::unique_ptr<render::PngRowWriter> png = render::PngRowWriter::start(
            options.width, options.height,
            [&png_file](std::string_view bytes, std::string& write_error) {
                return png_file->write(bytes, write_error);
            },
            error, render::colour_channels(model, options.style));
        if (!png) {
            return failed(error);
        }
        render::TiledOutput tiled_output;
        tiled_output.rows = [&png](std::span<const std::uint8_t> rows, std::string& write_error) {
            return png->write_rows(rows, write_error);
        };
        tiled_output.keep_svg_parts = !svg.empty();
        std::optional<render::TiledResult> result;
        try {
            result = render::render_tiled(model, options, *backend, gl, arguments.tile_size,
                                          tiled_output, error);
        } catch (const std::bad_alloc&) {
            return failed("not enough memory to render the " + std::to_string(options.width) + "x" +
                          std::to_string(options.height) +
                          " picture (a smaller --tile-size needs less)");
        }
        if (!result || !png->finish(error)) {
            if (error.find("GL_OUT_OF_MEMORY") != std::string::npos) {
                error += " (not enough memory: a smaller --tile-size needs less)";
            }
            return failed(error);
        }
        if (frame == range->first) {
            // The gpu is what a user expects; the cpu is said (the gpu where it asked the GL).
            if (arguments.verbose && !backend_reason.empty() &&
                (*backend == render::Backend::Cpu || backend_probed)) {
                progress.message("hfsketch render: --backend auto: " + backend_reason);
            }
            say_gl(result->gl, arguments.verbose, progress);
        }
        // The SVG first: when the PNG then fails, the SVG is removed again if it is new.
        const bool svg_existed = !svg.empty() && std::filesystem::exists(svg);
        if (!svg.empty() &&
            !write_file_atomically(
                svg,
                render::render_svg(result->width, result->height, result->strokes, result->line_ink,
                                   result->picture, options.style == render::Style::Watercolour),
                error)) {
            return failed(error);
        }
        if (!png_file->commit(error)) {
            if (!svg.empty() && !svg_existed) {
                std::filesystem::remove(svg);
            }
            return failed(error);
        }
        if (arguments.stats) {
            progress.message(stats_json(result->stats, result->gl,
                                        *backend == render::Backend::Gpu ? "gpu" : "cpu",
                                        result->tiles, peak_rss_mib()));
        }
        progress.frame_done();
    }
    progress.finish();
    return 0;
}

} // namespace hf::tool
