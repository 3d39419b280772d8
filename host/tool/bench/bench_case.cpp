#include "host/tool/bench/bench_case.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/stopwatch.hpp"
#include "host/tool/bench/bench_render.hpp"
#include "host/tool/bench/lipschitz_search.hpp"
#include "host/tool/bench/measures.hpp"
#include "host/tool/bench/timed_command.hpp"

namespace hf::tool::bench {

using render::Clock;
using render::milliseconds_since;

namespace {

/// Times --command-runs runs of the whole `hfsketch render` command in `style` into `result`:
/// cold (shader caches off), then warm (on, after one run that fills them), and their medians.
void time_commands(const BenchArguments& arguments, const std::string& model_path,
                   const std::string& style, StyleRow& result) {
    const std::filesystem::path output = std::filesystem::temp_directory_path() /
                                         ("hfsketch_bench_" + std::to_string(getpid()) + ".png");
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::vector<std::string> command = {
        self,  "render", model_path,     "-o",   output.string(), "--style",
        style, "--size", arguments.size, "--gl", arguments.gl};
    if (!arguments.gl_device.empty()) {
        command.insert(command.end(), {"--gl-device", arguments.gl_device});
    }
    for (int k = 0; k < arguments.command_runs; ++k) {
        result.commands.push_back(time_command(command, true));
    }
    time_command(command, false);
    for (int k = 0; k < arguments.command_runs; ++k) {
        result.commands_warm.push_back(time_command(command, false));
    }
    std::filesystem::remove(output);
    result.command_ms = median(result.commands);
    result.command_warm_ms = median(result.commands_warm);
}

} // namespace

StyleRow run_style(const BenchArguments& arguments, render::GpuRenderer& renderer,
                   const CompileResult& model, const std::string& style, const ModelRow& row) {
    StyleRow result;
    result.style = style;
    render::RenderOptions options = command_options(model, style, arguments.size);
    for (int k = 0; k < arguments.warmup; ++k) {
        gpu_render(renderer, options);
    }
    std::optional<render::RenderResult> last;
    std::vector<std::pair<std::string, std::vector<double>>> passes;
    for (int k = 0; k < arguments.runs; ++k) {
        last = gpu_render(renderer, options);
        result.frames.push_back(frame_ms(last->stats));
        for (const auto& timing : last->stats.pass_ms) {
            auto at = std::find_if(passes.begin(), passes.end(),
                                   [&](const auto& pass) { return pass.first == timing.first; });
            if (at == passes.end()) {
                passes.emplace_back(timing.first, std::vector<double>{});
                at = passes.end() - 1;
            }
            at->second.push_back(timing.second);
        }
    }
    for (const auto& [name, values] : passes) {
        result.pass_ms.emplace_back(name, median(values));
    }
    result.frame_ms = median(result.frames);
    result.frame_ms_min = *std::min_element(result.frames.begin(), result.frames.end());
    result.counts = counts_of(*last);
    const double full_pixels = static_cast<double>(options.width) * options.height;

    // The paper's marching at L*, measured at the full size when that fits the time cap.
    if (row.paper_lipschitz) {
        const LipschitzTry& found = row.tries.back();
        const double search_pixels =
            static_cast<double>(arguments.search_size) * arguments.search_size;
        const double estimate = found.ms * full_pixels / search_pixels;
        render::RenderOptions paper = options;
        paper.marching = render::Marching::Lipschitz;
        paper.lipschitz = *row.paper_lipschitz;
        if (estimate <= 1000.0 * arguments.time_cap) {
            const render::RenderResult measured = gpu_render(renderer, paper);
            result.paper_measured = true;
            result.paper_frame_ms = frame_ms(measured.stats);
            result.paper_counts = counts_of(measured);
            result.paper_cut_short = measured.stats.cut_short;
        } else {
            result.paper_frame_ms = estimate;
            result.paper_counts = found.counts;
        }
    }

    // The CPU reference at a smaller size, scaled by the pixel count.
    render::RenderOptions cpu = options;
    cpu.width = arguments.cpu_size;
    cpu.height = arguments.cpu_size;
    const Clock::time_point start = Clock::now();
    const render::RenderResult cpu_result = render::render_cpu(model, cpu);
    result.cpu_ms = milliseconds_since(start);
    result.cpu_ms_scaled =
        result.cpu_ms * full_pixels / (static_cast<double>(cpu.width) * cpu.height);
    result.cpu_counts = counts_of(cpu_result);
    result.cpu_evaluation = cpu_result.stats.evaluation;

    // The whole command, as a user runs it.
    time_commands(arguments, row.path, style, result);
    return result;
}

ModelRow run_model(const BenchArguments& arguments, const host::GlFunctions& gl,
                   const std::string& path) {
    ModelRow row;
    row.path = path;
    row.name = std::filesystem::path(path).stem().string();
    std::string error;
    const std::optional<SourceFile> source = read_source_file(path, error);
    if (!source) {
        throw BenchFailure{error};
    }
    CompileOptions compile_options;
    compile_options.validate_glsl = false;
    const CompileResult model = compile(*source, compile_options);
    if (!model.ok) {
        throw BenchFailure{path + " has errors:\n" +
                           format_diagnostics(*source, model.diagnostics)};
    }
    std::cerr << "hfsketch bench: " << row.name << "\n";

    // Compile: link the programs, then the first frame at the full size, where llvmpipe compiles
    // the shader variant for the targets' formats and sizes (a power-of-two texture gets
    // another variant than the rest); compile = link + first frame - median later frame.
    const Clock::time_point start = Clock::now();
    std::optional<render::GpuRenderer> renderer = render::GpuRenderer::create(gl, model, error);
    if (!renderer) {
        throw BenchFailure{error};
    }
    row.link_ms = milliseconds_since(start);
    std::stringstream list(arguments.styles);
    std::string first_style;
    std::getline(list, first_style, ',');
    row.first_frame_ms =
        frame_ms(gpu_render(*renderer, command_options(model, first_style, arguments.size)).stats);

    search_lipschitz(arguments, *renderer, model, row);
    std::string style = first_style;
    do {
        std::cerr << "  " << style << "\n";
        row.styles.push_back(run_style(arguments, *renderer, model, style, row));
    } while (std::getline(list, style, ','));
    row.compile_ms = row.link_ms + row.first_frame_ms - row.styles.front().frame_ms;
    return row;
}

} // namespace hf::tool::bench
