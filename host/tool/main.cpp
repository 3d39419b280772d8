// hfsketch: renders HyperFun models in the artistic styles of Suzuki (2004). Subcommands:
// `render` (headless, to a PNG), `view` (the real-time viewer, in a window) and `bench` (the
// speed benchmark).

#include <CLI/CLI.hpp>

#include "hf2glsl/cli/docs_option.hpp"
#include "hf2glsl/cli/version.hpp"
#include "host/tool/bench_command.hpp"
#include "host/tool/gl_device_cli.hpp"
#include "host/tool/render_command.hpp"
#include "host/tool/view_command.hpp"

int main(int argc, char** argv) {
    CLI::App app{"hfsketch: renders HyperFun models (f >= 0 inside) as silhouettes, dithering "
                 "and pencil strokes on the GPU (OpenGL 4.5, headless through EGL or OSMesa, or "
                 "in a window)."};
    app.require_subcommand(1);
    hf::tool::RenderArguments render_arguments;
    const CLI::App* render = hf::tool::add_render_command(app, render_arguments);
    hf::tool::ViewArguments view_arguments;
    const CLI::App* view = hf::tool::add_view_command(app, view_arguments);
    hf::tool::BenchArguments bench_arguments;
    const CLI::App* bench = hf::tool::add_bench_command(app, bench_arguments);
    app.set_version_flag(
        "--version",
        [] { return hf::cli::version_line("hfsketch") + "\n" + hf::tool::describe_default_gl(); },
        "Print the version, the git commit it was built from and the GL that `hfsketch render` "
        "would use, and exit");
    hf::cli::add_docs_option(app, "hfsketch");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help, --version, --generate-docs; a failed --generate-docs check-help has said why.
        if (e.get_exit_code() == 0 || e.get_name() == "RuntimeError") {
            return app.exit(e);
        }
        // One line, as every other failure of the command.
        std::cerr << "hfsketch: " << e.what() << " (see hfsketch --help)\n";
        return 2;
    }
    if (render->parsed()) {
        return hf::tool::run_render(render_arguments);
    }
    if (view->parsed()) {
        return hf::tool::run_view(view_arguments);
    }
    if (bench->parsed()) {
        return hf::tool::run_bench(bench_arguments);
    }
    return 2;
}
