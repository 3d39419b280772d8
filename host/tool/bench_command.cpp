#include "host/tool/bench_command.hpp"

#include <iostream>
#include <memory>

#include "hf2glsl/atomic_write.hpp"
#include "host/context/egl_context.hpp"
#include "host/context/osmesa_context.hpp"
#include "host/tool/bench/bench_case.hpp"
#include "host/tool/bench/bench_json.hpp"
#include "host/tool/bench/bench_table.hpp"
#include "host/tool/bench/machine.hpp"
#include "host/tool/bench/model_list.hpp"
#include "host/tool/bench/timed_command.hpp"
#include "host/tool/gl_device_cli.hpp"
#include "host/tool/render_options_cli.hpp"

namespace hf::tool {

namespace {

constexpr int k_exit_failed = 1;
constexpr int k_exit_usage = 2;

} // namespace

CLI::App* add_bench_command(CLI::App& app, BenchArguments& arguments) {
    CLI::App* bench = app.add_subcommand(
        "bench", "Time the GPU renderer, the CPU reference and the paper's Lipschitz marching on "
                 "models (README.md, 'Benchmark'); a table on stdout, JSON to --json");
    bench->add_option("models", arguments.models,
                      "HyperFun model files; default: sphere, chair, ant and tiger of "
                      "--models-dir");
    bench->add_option("--models-dir", arguments.models_dir, "Folder of the default models")
        ->capture_default_str();
    bench->add_flag("--corpus", arguments.corpus,
                    "Every model of --models-dir and of its others/ and corpus/ folders (the "
                    "speed corpus, README.md 'Benchmark') instead of the four");
    bench->add_option("--size", arguments.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    bench->add_option("--styles", arguments.styles, "Comma-separated styles")
        ->capture_default_str();
    bench->add_option("--runs", arguments.runs, "Timed frames per model and style")
        ->capture_default_str();
    bench->add_option("--warmup", arguments.warmup, "Untimed frames before them")
        ->capture_default_str();
    bench
        ->add_option("--command-runs", arguments.command_runs,
                     "Runs of the whole hfsketch render command per model and style")
        ->capture_default_str();
    bench
        ->add_option("--search-size", arguments.search_size,
                     "Square image size of the dense reference and the Lipschitz search")
        ->capture_default_str();
    bench->add_option("--lipschitz", arguments.lipschitz, "Lipschitz values to try, smallest first")
        ->capture_default_str();
    bench
        ->add_option("--agreement", arguments.agreement,
                     "Fraction of pixels whose hit must agree with the dense reference")
        ->capture_default_str();
    bench
        ->add_option("--time-cap", arguments.time_cap,
                     "Seconds one render of the paper's marching may take (beyond: estimated)")
        ->capture_default_str();
    bench
        ->add_option("--cpu-size", arguments.cpu_size,
                     "Square image size of the CPU reference's renders")
        ->capture_default_str();
    bench->add_option("--json", arguments.json, "JSON file to write")->capture_default_str();
    bench->add_option("--gl", arguments.gl, "Headless GL: egl or osmesa")->capture_default_str();
    add_gl_device_option(*bench, arguments.gl_device);
    return bench;
}

int run_bench(const BenchArguments& arguments) {
    if (arguments.gl != "egl" && arguments.gl != "osmesa") {
        std::cerr << "hfsketch bench: unknown --gl '" << arguments.gl << "' (egl or osmesa)\n";
        return k_exit_usage;
    }
    GlDeviceChoice device;
    try {
        device = parse_gl_device(arguments.gl_device);
    } catch (const UsageError& usage) {
        std::cerr << "hfsketch bench: " << usage.message << "\n";
        return k_exit_usage;
    }
    std::string error;
    if (device.list) {
        if (print_gl_devices(std::cout, error)) {
            return 0;
        }
        std::cerr << "hfsketch bench: " << error << "\n";
        return k_exit_failed;
    }
    if (device.device && arguments.gl != "egl") {
        std::cerr << "hfsketch bench: --gl-device needs --gl egl\n";
        return k_exit_usage;
    }
    if (arguments.corpus && !arguments.models.empty()) {
        std::cerr << "hfsketch bench: give model files or --corpus, not both\n";
        return k_exit_usage;
    }
    if (arguments.runs < 1 || arguments.warmup < 0 || arguments.command_runs < 1 ||
        arguments.search_size < 1 || arguments.cpu_size < 1 || !(arguments.time_cap > 0)) {
        std::cerr << "hfsketch bench: --runs, --command-runs, --search-size and --cpu-size must "
                     "be at least 1, --warmup at least 0, --time-cap positive\n";
        return k_exit_usage;
    }
    // Compile times are those of a first run: no driver shader cache (command runs choose).
    bench::switch_shader_caches_off();
    std::unique_ptr<host::GlContext> context =
        arguments.gl == "egl" ? host::create_egl_surfaceless_context(error, {device.device})
                              : host::create_osmesa_context(error);
    if (!context) {
        std::cerr << "hfsketch bench: " << error << "\n";
        return k_exit_failed;
    }
    if (!context->software_fallback().empty()) {
        std::cerr << "hfsketch bench: warning: " << context->software_fallback() << "\n";
    }
    const std::string started = bench::utc_now();
    const Json machine = bench::machine_json(*context);
    std::vector<bench::ModelRow> rows;
    try {
        for (const std::string& model : bench::model_list(arguments)) {
            rows.push_back(bench::run_model(arguments, context->gl(), model));
        }
    } catch (const bench::BenchFailure& failure) {
        std::cerr << "hfsketch bench: " << failure.message << "\n";
        return k_exit_failed;
    } catch (const UsageError& usage) {
        std::cerr << "hfsketch bench: " << usage.message << "\n";
        return k_exit_usage;
    }

    std::cout << "GL: " << context->describe() << "\nMachine: " << machine.dump() << "\n\n"
              << bench::table(rows, arguments)
              << "\nTargets (issue 5: this machine, 600x600, strokes):\n"
              << bench::targets(rows);
    const Json json = bench::bench_json(started, bench::utc_now(), machine, arguments, rows);
    if (!write_file_atomically(arguments.json, json.dump() + "\n", error)) {
        std::cerr << "hfsketch bench: " << error << "\n";
        return k_exit_failed;
    }
    return 0;
}

} // namespace hf::tool
