#include "host/tool/bench_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <spawn.h>
#include <sstream>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "hf2glsl/atomic_write.hpp"
#include "hf2glsl/compile.hpp"
#include "host/context/egl_context.hpp"
#include "host/context/osmesa_context.hpp"
#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/tool/gl_device_cli.hpp"
#include "host/tool/json_text.hpp"
#include "host/tool/render_options_cli.hpp"

extern char** environ;

namespace hf::tool {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int k_exit_failed = 1;
constexpr int k_exit_usage = 2;

/// The paper's test models, in models/.
constexpr const char* k_default_models[] = {"sphere.hf", "chair.hf", "ant.hf", "tiger.hf"};

/// The targets of issue 5 (this machine, llvmpipe, 600x600, strokes).
constexpr double k_target_tiger_frame_ms = 250;
constexpr double k_target_tiger_command_ms = 1500;
constexpr double k_target_sphere_frame_ms = 15;
constexpr double k_target_evaluation_ratio = 10;

struct BenchFailure {
    std::string message;
};

double milliseconds_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
    if (values.empty()) {
        return 0;
    }
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Milliseconds of the drawing passes of a render (every pass but the read-back and the
/// outlines, which the viewer does not do; "context" and "shaders" are not in a frame).
double frame_ms(const render::RenderStats& stats) {
    double sum = 0;
    for (const auto& [name, ms] : stats.pass_ms) {
        if (name != "readback" && name != "outlines" && name != "context" && name != "shaders") {
            sum += ms;
        }
    }
    return sum;
}

/// Fraction of pixels where two hit masks agree.
double mask_agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    if (a.size() != b.size() || a.empty()) {
        return 0;
    }
    std::size_t same = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        same += a[k] == b[k] ? 1 : 0;
    }
    return static_cast<double>(same) / static_cast<double>(a.size());
}

std::string read_first_line(const std::string& path, const std::string& key) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (key.empty() || line.rfind(key, 0) == 0) {
            const std::size_t colon = line.find(':');
            return key.empty() || colon == std::string::npos ? line : line.substr(colon + 2);
        }
    }
    return "unknown";
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

std::string number(double value, int digits = 3) {
    if (!std::isfinite(value)) {
        return "null";
    }
    char text[48];
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    return text;
}

/// A small JSON object writer: fields in the order they are added.
class JsonObject {
  public:
    JsonObject& add(const std::string& key, const std::string& raw) {
        text_ += (text_.empty() ? "" : ",") + json_quoted(key) + ":" + raw;
        return *this;
    }
    JsonObject& add_string(const std::string& key, const std::string& value) {
        return add(key, json_quoted(value));
    }
    JsonObject& add_number(const std::string& key, double value, int digits = 3) {
        return add(key, number(value, digits));
    }
    std::string str() const { return "{" + text_ + "}"; }

  private:
    std::string text_;
};

std::string json_array(const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) {
        text += (text.empty() ? "" : ",") + item;
    }
    return "[" + text + "]";
}

/// Environment variables that switch the drivers' on-disk shader caches off (Mesa, NVIDIA).
constexpr const char* k_no_shader_cache[] = {"MESA_SHADER_CACHE_DISABLE=true",
                                             "__GL_SHADER_DISK_CACHE=0"};

/// This process's environment, with the shader caches switched off when `cold`, else with
/// those variables removed.
std::vector<std::string> command_environment(bool cold) {
    std::vector<std::string> env;
    for (char** entry = environ; *entry != nullptr; ++entry) {
        const std::string text = *entry;
        bool cache_variable = false;
        for (const char* variable : k_no_shader_cache) {
            const std::string name = std::string(variable).substr(0, std::string(variable).find('=') + 1);
            cache_variable = cache_variable || text.rfind(name, 0) == 0;
        }
        if (!cache_variable) {
            env.push_back(text);
        }
    }
    if (cold) {
        env.insert(env.end(), std::begin(k_no_shader_cache), std::end(k_no_shader_cache));
    }
    return env;
}

/// Wall-clock milliseconds of the command `argv` (output to /dev/null), with the drivers'
/// shader caches off when `cold`; throws BenchFailure when it cannot run or exits non-zero.
double time_command(const std::vector<std::string>& argv, bool cold) {
    std::vector<std::string> env_text = command_environment(cold);
    std::vector<char*> env;
    for (std::string& entry : env_text) {
        env.push_back(entry.data());
    }
    env.push_back(nullptr);
    std::vector<char*> args;
    for (const std::string& arg : argv) {
        args.push_back(const_cast<char*>(arg.c_str()));
    }
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const Clock::time_point start = Clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        throw BenchFailure{"cannot run " + argv[0]};
    }
    int status = 0;
    waitpid(pid, &status, 0);
    const double ms = milliseconds_since(start);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::string command;
        for (const std::string& arg : argv) {
            command += (command.empty() ? "" : " ") + arg;
        }
        throw BenchFailure{"'" + command + "' failed"};
    }
    return ms;
}

/// The render options `hfsketch render MODEL --style STYLE --size SIZE` would use.
render::RenderOptions command_options(const CompileResult& model, const std::string& style,
                                      const std::string& size) {
    RenderOptionArguments arguments;
    arguments.style = style;
    arguments.size = size;
    return make_render_options(arguments, model.info);
}

struct Counts {
    double points_per_pixel = 0;
    double intervals_per_pixel = 0;
    double hit_fraction = 0;
};

Counts counts_of(const render::RenderResult& result) {
    const double pixels = static_cast<double>(std::max<long long>(result.stats.pixels, 1));
    Counts counts;
    counts.points_per_pixel = static_cast<double>(result.stats.field_evaluations) / pixels;
    counts.intervals_per_pixel = static_cast<double>(result.stats.interval_evaluations) / pixels;
    counts.hit_fraction = static_cast<double>(result.stats.hits) / pixels;
    return counts;
}

std::string counts_json(const Counts& counts) {
    return JsonObject()
        .add_number("points_per_pixel", counts.points_per_pixel)
        .add_number("intervals_per_pixel", counts.intervals_per_pixel)
        .add_number("hit_fraction", counts.hit_fraction, 5)
        .str();
}

/// One row of the table: a model in a style.
struct StyleRow {
    std::string style;
    double frame_ms = 0;
    double frame_ms_min = 0;
    std::vector<double> frames;
    /// Median milliseconds of each pass of the frame, in pass order.
    std::vector<std::pair<std::string, double>> pass_ms;
    Counts counts;
    /// The whole command with the shader caches off (cold) and on, after one run that fills
    /// them (warm).
    double command_ms = 0;
    std::vector<double> commands;
    double command_warm_ms = 0;
    std::vector<double> commands_warm;
    double cpu_ms = 0;
    double cpu_ms_scaled = 0;
    Counts cpu_counts;
    /// The paper's marching at L* (when found): frame ms at the full size, measured or scaled
    /// from the search size, and its counts.
    bool paper_measured = false;
    double paper_frame_ms = NAN;
    Counts paper_counts;
    /// Pixel rays of that frame llvmpipe cut short (the time is then a lower bound).
    long long paper_cut_short = 0;
};

struct LipschitzTry {
    double lipschitz = 0;
    double agreement = 0;
    double ms = 0;
    Counts counts;
    /// Pixel rays llvmpipe cut short; the try then ran on the CPU reference.
    long long gpu_cut_short = 0;
    bool on_cpu = false;
};

struct ModelRow {
    std::string name;
    std::string path;
    /// Linking the programs, the first frame and the compile (link + first frame - median
    /// frame of the first style).
    double link_ms = 0;
    double first_frame_ms = 0;
    double compile_ms = 0;
    double dense_ms = 0;
    Counts dense_counts;
    /// The default marching at the search size.
    Counts search_counts;
    std::vector<LipschitzTry> tries;
    std::optional<double> paper_lipschitz;
    bool search_capped = false;
    std::vector<StyleRow> styles;
};

class Bench {
  public:
    Bench(const BenchArguments& arguments, const host::GlFunctions& gl)
        : arguments_(arguments), gl_(gl) {}

    ModelRow run_model(const std::string& path);

  private:
    std::optional<render::RenderResult> gpu_render(render::GpuRenderer& renderer,
                                                   const render::RenderOptions& options) {
        std::string error;
        std::optional<render::RenderResult> result = renderer.render(options, error);
        if (!result) {
            throw BenchFailure{error};
        }
        return result;
    }

    void search_lipschitz(render::GpuRenderer& renderer, const CompileResult& model,
                          ModelRow& row);
    StyleRow run_style(render::GpuRenderer& renderer, const CompileResult& model,
                       const std::string& style, const ModelRow& row);

    const BenchArguments& arguments_;
    const host::GlFunctions& gl_;
};

void Bench::search_lipschitz(render::GpuRenderer& renderer, const CompileResult& model,
                             ModelRow& row) {
    const std::string search_size =
        std::to_string(arguments_.search_size) + "x" + std::to_string(arguments_.search_size);
    render::RenderOptions options = command_options(model, "shaded", search_size);
    Clock::time_point start = Clock::now();
    std::string error;
    const std::optional<render::RenderResult> dense = renderer.dense_hits(options, error);
    if (!dense) {
        throw BenchFailure{error};
    }
    row.dense_ms = milliseconds_since(start);
    row.dense_counts = counts_of(*dense);
    // The default marching at the same size, for evaluation counts like for like.
    row.search_counts = counts_of(*gpu_render(renderer, options));

    const std::optional<std::vector<double>> values =
        parse_number_list(arguments_.lipschitz, error);
    for (double lipschitz : values.value_or(std::vector<double>{})) {
        options.marching = render::Marching::Lipschitz;
        options.lipschitz = lipschitz;
        start = Clock::now();
        std::optional<render::RenderResult> result = gpu_render(renderer, options);
        LipschitzTry attempt;
        attempt.lipschitz = lipschitz;
        attempt.ms = milliseconds_since(start);
        if (result->stats.cut_short > 0) {
            // llvmpipe's loop limit ended some rays: their hits are not known. The CPU
            // reference runs the same marching to the end.
            attempt.gpu_cut_short = result->stats.cut_short;
            start = Clock::now();
            result = render::render_cpu(model, options);
            attempt.on_cpu = true;
            attempt.ms = milliseconds_since(start);
        }
        attempt.agreement = mask_agreement(result->hit_mask, dense->hit_mask);
        attempt.counts = counts_of(*result);
        row.tries.push_back(attempt);
        std::cerr << "  lipschitz " << lipschitz << ": agreement " << number(attempt.agreement, 5)
                  << ", " << number(attempt.ms, 0) << " ms at " << search_size
                  << (attempt.on_cpu ? " on the CPU (cut short on the GPU)" : "") << "\n";
        if (attempt.agreement >= arguments_.agreement) {
            row.paper_lipschitz = lipschitz;
            return;
        }
        if (attempt.ms > 1000.0 * arguments_.time_cap) {
            row.search_capped = true;
            return;
        }
    }
}

StyleRow Bench::run_style(render::GpuRenderer& renderer, const CompileResult& model,
                          const std::string& style, const ModelRow& row) {
    StyleRow result;
    result.style = style;
    render::RenderOptions options = command_options(model, style, arguments_.size);
    for (int k = 0; k < arguments_.warmup; ++k) {
        gpu_render(renderer, options);
    }
    std::optional<render::RenderResult> last;
    std::vector<std::pair<std::string, std::vector<double>>> passes;
    for (int k = 0; k < arguments_.runs; ++k) {
        last = gpu_render(renderer, options);
        result.frames.push_back(frame_ms(last->stats));
        for (const auto& [name, ms] : last->stats.pass_ms) {
            auto at = std::find_if(passes.begin(), passes.end(),
                                   [&](const auto& pass) { return pass.first == name; });
            if (at == passes.end()) {
                passes.emplace_back(name, std::vector<double>{});
                at = passes.end() - 1;
            }
            at->second.push_back(ms);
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
            static_cast<double>(arguments_.search_size) * arguments_.search_size;
        const double estimate = found.ms * full_pixels / search_pixels;
        render::RenderOptions paper = options;
        paper.marching = render::Marching::Lipschitz;
        paper.lipschitz = *row.paper_lipschitz;
        if (estimate <= 1000.0 * arguments_.time_cap) {
            const std::optional<render::RenderResult> measured = gpu_render(renderer, paper);
            result.paper_measured = true;
            result.paper_frame_ms = frame_ms(measured->stats);
            result.paper_counts = counts_of(*measured);
            result.paper_cut_short = measured->stats.cut_short;
        } else {
            result.paper_frame_ms = estimate;
            result.paper_counts = found.counts;
        }
    }

    // The CPU reference at a smaller size, scaled by the pixel count.
    render::RenderOptions cpu = options;
    cpu.width = arguments_.cpu_size;
    cpu.height = arguments_.cpu_size;
    const Clock::time_point start = Clock::now();
    const render::RenderResult cpu_result = render::render_cpu(model, cpu);
    result.cpu_ms = milliseconds_since(start);
    result.cpu_ms_scaled =
        result.cpu_ms * full_pixels / (static_cast<double>(cpu.width) * cpu.height);
    result.cpu_counts = counts_of(cpu_result);

    // The whole command, as a user runs it.
    const std::filesystem::path output =
        std::filesystem::temp_directory_path() /
        ("hfsketch_bench_" + std::to_string(getpid()) + ".png");
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::vector<std::string> command = {self,    "render", row.path,        "-o",
                                        output.string(), "--style", style, "--size",
                                        arguments_.size, "--gl",  arguments_.gl};
    if (!arguments_.gl_device.empty()) {
        command.insert(command.end(), {"--gl-device", arguments_.gl_device});
    }
    for (int k = 0; k < arguments_.command_runs; ++k) {
        result.commands.push_back(time_command(command, true));
    }
    time_command(command, false);
    for (int k = 0; k < arguments_.command_runs; ++k) {
        result.commands_warm.push_back(time_command(command, false));
    }
    std::filesystem::remove(output);
    result.command_ms = median(result.commands);
    result.command_warm_ms = median(result.commands_warm);
    return result;
}

ModelRow Bench::run_model(const std::string& path) {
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
        throw BenchFailure{path + " has errors:\n" + format_diagnostics(*source, model.diagnostics)};
    }
    std::cerr << "hfsketch bench: " << row.name << "\n";

    // Compile: link the programs, then the first frame at the full size, where llvmpipe compiles
    // the shader variant for the targets' formats and sizes (a power-of-two texture gets
    // another variant than the rest); compile = link + first frame - median later frame.
    Clock::time_point start = Clock::now();
    std::optional<render::GpuRenderer> renderer = render::GpuRenderer::create(gl_, model, error);
    if (!renderer) {
        throw BenchFailure{error};
    }
    row.link_ms = milliseconds_since(start);
    std::stringstream list(arguments_.styles);
    std::string first_style;
    std::getline(list, first_style, ',');
    row.first_frame_ms =
        frame_ms(gpu_render(*renderer, command_options(model, first_style, arguments_.size))->stats);

    search_lipschitz(*renderer, model, row);
    std::string style = first_style;
    do {
        std::cerr << "  " << style << "\n";
        row.styles.push_back(run_style(*renderer, model, style, row));
    } while (std::getline(list, style, ','));
    row.compile_ms = row.link_ms + row.first_frame_ms - row.styles.front().frame_ms;
    return row;
}

std::string lipschitz_text(const ModelRow& row) {
    if (row.paper_lipschitz) {
        return number(*row.paper_lipschitz, 0);
    }
    return row.search_capped ? "capped" : "none";
}

/// Median milliseconds of the passes that march rays (tiles, mega-pixels, pixels).
double marching_ms(const StyleRow& style) {
    double sum = 0;
    for (const auto& [name, ms] : style.pass_ms) {
        if (name == "tiles" || name == "megapixels" || name == "pixels") {
            sum += ms;
        }
    }
    return sum;
}

/// Evaluations per pixel at the search size: the paper's marching at L* and ours.
double paper_search_evaluations(const ModelRow& row) {
    return row.tries.back().counts.points_per_pixel;
}
double our_search_evaluations(const ModelRow& row) {
    return row.search_counts.points_per_pixel + row.search_counts.intervals_per_pixel;
}

/// The table (GitHub markdown) of every model and style.
std::string table(const std::vector<ModelRow>& rows, const BenchArguments& arguments) {
    std::ostringstream out;
    out << "| model | style | GPU frame ms | of it marching | points/px | intervals/px | compile ms "
           "| command ms cold / warm | CPU ref ms | paper L | paper frame ms | evals/px paper / "
           "ours | evals ratio | x paper | x CPU |\n";
    out << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const ModelRow& row : rows) {
        for (const StyleRow& style : row.styles) {
            const bool paper = row.paper_lipschitz.has_value();
            std::string paper_frame = "-";
            if (paper) {
                paper_frame = number(style.paper_frame_ms, 0);
                paper_frame += !style.paper_measured   ? " (est.)"
                               : style.paper_cut_short ? " (cut short)"
                                                       : "";
            }
            out << "| " << row.name << " | " << style.style << " | " << number(style.frame_ms, 1)
                << " | " << number(marching_ms(style), 1) << " | "
                << number(style.counts.points_per_pixel, 1) << " | "
                << number(style.counts.intervals_per_pixel, 1) << " | " << number(row.compile_ms, 0)
                << " | " << number(style.command_ms, 0) << " / " << number(style.command_warm_ms, 0)
                << " | " << number(style.cpu_ms_scaled, 0) << " | " << lipschitz_text(row) << " | "
                << paper_frame << " | "
                << (paper ? number(paper_search_evaluations(row), 1) + " / " +
                                number(our_search_evaluations(row), 1)
                          : "-")
                << " | "
                << (paper ? number(paper_search_evaluations(row) / our_search_evaluations(row), 1)
                          : "-")
                << " | " << (paper ? number(style.paper_frame_ms / style.frame_ms, 1) : "-")
                << " | " << number(style.cpu_ms_scaled / style.frame_ms, 1) << " |\n";
        }
    }
    const std::string search =
        std::to_string(arguments.search_size) + "x" + std::to_string(arguments.search_size);
    out << "\nGPU frame: median of " << arguments.runs << " frames after " << arguments.warmup
        << " warm-up, one context, programs compiled once (every drawing pass, no read-back); "
           "of it marching: the passes that march rays (tiles, mega-pixels, pixels), the rest is "
           "strokes, lines and composite. points/px, intervals/px: field evaluations at points and over boxes per image pixel "
           "(tiles and block centres included), at the full size. compile: linking the programs "
           "plus the first full-size frame minus a later one (llvmpipe compiles the shaders at "
           "the first draw), with the driver's shader cache off. command: the whole `hfsketch render MODEL -o OUT.png --style S` "
           "(median of "
        << arguments.command_runs
        << "), cold: the shader cache off, warm: on and filled by a run before. CPU ref: the "
           "CPU reference (interval marching) at "
        << arguments.cpu_size << "x" << arguments.cpu_size
        << ", scaled by the pixel count. paper L: the smallest Lipschitz value of the list whose "
           "hit mask agrees with the dense reference at "
        << search << " on at least " << number(100.0 * arguments.agreement, 1)
        << "% of the pixels (both on the GPU; a try whose rays llvmpipe's loop limit cuts short "
           "runs on the CPU reference). paper frame: the paper's marching at L, measured at the "
           "full size when that should take under "
        << number(arguments.time_cap, 0)
        << " s, else scaled from the search size (est.); (cut short): llvmpipe's loop limit ended "
           "some of its rays, so the time is a lower bound. evals/px paper / ours and their "
           "ratio: at "
        << search
        << ", the paper's marching at L against ours (points + intervals). x paper, x CPU: how "
           "many times faster our GPU frame is.\n";
    return out.str();
}

/// Each target of issue 5 that the rows measure, met or missed and by how much.
std::string targets(const std::vector<ModelRow>& rows) {
    std::ostringstream out;
    auto line = [&](const std::string& what, double value, double target, bool at_most) {
        const bool met = at_most ? value <= target : value >= target;
        out << "- " << what << ": " << number(value, 1) << " (target " << (at_most ? "<= " : ">= ")
            << number(target, 0) << "): "
            << (met ? "met"
                    : "missed by a factor " + number(at_most ? value / target : target / value, 1))
            << "\n";
    };
    for (const ModelRow& row : rows) {
        if (row.paper_lipschitz) {
            line(row.name + " evals ratio vs the paper", 
                 paper_search_evaluations(row) / our_search_evaluations(row),
                 k_target_evaluation_ratio, false);
        } else {
            out << "- " << row.name
                << " evals ratio vs the paper: no Lipschitz value of the list matched ("
                << lipschitz_text(row) << ")\n";
        }
        for (const StyleRow& style : row.styles) {
            if (style.style != "strokes") {
                continue;
            }
            if (row.name == "tiger") {
                line("tiger strokes frame ms", style.frame_ms, k_target_tiger_frame_ms, true);
                line("tiger strokes command ms (shader cache off)", style.command_ms,
                     k_target_tiger_command_ms, true);
                line("tiger strokes command ms (shader cache warm)", style.command_warm_ms,
                     k_target_tiger_command_ms, true);
            }
            if (row.name == "sphere") {
                line("sphere strokes frame ms", style.frame_ms, k_target_sphere_frame_ms, true);
            }
        }
    }
    return out.str();
}

std::string model_json(const ModelRow& row) {
    std::vector<std::string> tries;
    for (const LipschitzTry& attempt : row.tries) {
        tries.push_back(JsonObject()
                            .add_number("lipschitz", attempt.lipschitz)
                            .add_number("agreement", attempt.agreement, 6)
                            .add_number("ms", attempt.ms)
                            .add("counts", counts_json(attempt.counts))
                            .add_number("gpu_cut_short", static_cast<double>(attempt.gpu_cut_short), 0)
                            .add("on_cpu", attempt.on_cpu ? "true" : "false")
                            .str());
    }
    std::vector<std::string> styles;
    for (const StyleRow& style : row.styles) {
        std::vector<std::string> frames;
        for (double ms : style.frames) {
            frames.push_back(number(ms));
        }
        std::vector<std::string> commands;
        for (double ms : style.commands) {
            commands.push_back(number(ms));
        }
        std::vector<std::string> commands_warm;
        for (double ms : style.commands_warm) {
            commands_warm.push_back(number(ms));
        }
        const double ours = style.counts.points_per_pixel + style.counts.intervals_per_pixel;
        const bool paper = row.paper_lipschitz.has_value();
        styles.push_back(
            JsonObject()
                .add_string("style", style.style)
                .add_number("frame_ms_median", style.frame_ms)
                .add_number("frame_ms_min", style.frame_ms_min)
                .add("frame_ms", json_array(frames))
                .add("pass_ms_median", [&] {
                    JsonObject passes;
                    for (const auto& [name, ms] : style.pass_ms) {
                        passes.add_number(name, ms);
                    }
                    return passes.str();
                }())
                .add("counts", counts_json(style.counts))
                .add_number("command_cold_ms_median", style.command_ms)
                .add("command_cold_ms", json_array(commands))
                .add_number("command_warm_ms_median", style.command_warm_ms)
                .add("command_warm_ms", json_array(commands_warm))
                .add("cpu_reference", JsonObject()
                                          .add_number("ms", style.cpu_ms)
                                          .add_number("ms_scaled_to_full_size",
                                                      style.cpu_ms_scaled)
                                          .add("counts", counts_json(style.cpu_counts))
                                          .str())
                .add("paper", paper ? JsonObject()
                                          .add_number("lipschitz", *row.paper_lipschitz)
                                          .add_number("frame_ms", style.paper_frame_ms)
                                          .add("frame_measured",
                                               style.paper_measured ? "true" : "false")
                                          .add_number("frame_cut_short",
                                                      static_cast<double>(style.paper_cut_short), 0)
                                          .add("counts", counts_json(style.paper_counts))
                                          .str()
                                    : "null")
                .add("ratios",
                     JsonObject()
                         .add_number("paper_evaluations_over_ours_at_search_size",
                                     paper ? paper_search_evaluations(row) /
                                                 our_search_evaluations(row)
                                           : NAN)
                         .add_number("paper_evaluations_over_ours_at_full_size",
                                     paper ? style.paper_counts.points_per_pixel / ours : NAN)
                         .add_number("paper_frame_over_ours",
                                     paper ? style.paper_frame_ms / style.frame_ms : NAN)
                         .add_number("cpu_over_gpu", style.cpu_ms_scaled / style.frame_ms)
                         .add_number("compile_over_command_cold", row.compile_ms / style.command_ms)
                         .str())
                .str());
    }
    return JsonObject()
        .add_string("model", row.name)
        .add_string("path", row.path)
        .add_number("link_ms", row.link_ms)
        .add_number("first_frame_ms", row.first_frame_ms)
        .add_number("compile_ms", row.compile_ms)
        .add("dense_reference", JsonObject()
                                    .add_number("ms", row.dense_ms)
                                    .add("counts", counts_json(row.dense_counts))
                                    .str())
        .add("default_marching_at_search_size", counts_json(row.search_counts))
        .add("lipschitz_search", json_array(tries))
        .add("paper_lipschitz", row.paper_lipschitz ? number(*row.paper_lipschitz) : "null")
        .add("search_capped", row.search_capped ? "true" : "false")
        .add("styles", json_array(styles))
        .str();
}

/// The machine: CPU, OS and the GL of `context` (gl: GlContext::describe, and its parts).
std::string machine_json(const host::GlContext& context) {
    utsname name{};
    uname(&name);
    return JsonObject()
        .add_string("cpu", read_first_line("/proc/cpuinfo", "model name"))
        .add_number("cores", std::thread::hardware_concurrency(), 0)
        .add_string("os", std::string(name.sysname) + " " + name.release + " " + name.machine)
        .add_string("gl", context.describe())
        .add_string("gl_vendor", context.gl_string(GL_VENDOR))
        .add_string("gl_renderer", context.gl_string(GL_RENDERER))
        .add_string("gl_version", context.gl_string(GL_VERSION))
        .add_string("load_average", read_first_line("/proc/loadavg", ""))
        .str();
}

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
    bench->add_option("--size", arguments.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    bench->add_option("--styles", arguments.styles, "Comma-separated styles")
        ->capture_default_str();
    bench->add_option("--runs", arguments.runs, "Timed frames per model and style")
        ->capture_default_str();
    bench->add_option("--warmup", arguments.warmup, "Untimed frames before them")
        ->capture_default_str();
    bench->add_option("--command-runs", arguments.command_runs,
                      "Runs of the whole hfsketch render command per model and style")
        ->capture_default_str();
    bench->add_option("--search-size", arguments.search_size,
                      "Square image size of the dense reference and the Lipschitz search")
        ->capture_default_str();
    bench->add_option("--lipschitz", arguments.lipschitz,
                      "Lipschitz values to try, smallest first")
        ->capture_default_str();
    bench->add_option("--agreement", arguments.agreement,
                      "Fraction of pixels whose hit must agree with the dense reference")
        ->capture_default_str();
    bench->add_option("--time-cap", arguments.time_cap,
                      "Seconds one render of the paper's marching may take (beyond: estimated)")
        ->capture_default_str();
    bench->add_option("--cpu-size", arguments.cpu_size,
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
    if (arguments.runs < 1 || arguments.warmup < 0 || arguments.command_runs < 1 ||
        arguments.search_size < 1 || arguments.cpu_size < 1 || !(arguments.time_cap > 0)) {
        std::cerr << "hfsketch bench: --runs, --command-runs, --search-size and --cpu-size must "
                     "be at least 1, --warmup at least 0, --time-cap positive\n";
        return k_exit_usage;
    }
    std::vector<std::string> models = arguments.models;
    if (models.empty()) {
        for (const char* name : k_default_models) {
            models.push_back((std::filesystem::path(arguments.models_dir) / name).string());
        }
    }
    // Compile times are those of a first run: no driver shader cache (command runs choose).
    for (const char* variable : k_no_shader_cache) {
        putenv(const_cast<char*>(variable));
    }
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
    const std::string started = utc_now();
    const std::string machine = machine_json(*context);
    std::vector<ModelRow> rows;
    try {
        Bench bench(arguments, context->gl());
        for (const std::string& model : models) {
            rows.push_back(bench.run_model(model));
        }
    } catch (const BenchFailure& failure) {
        std::cerr << "hfsketch bench: " << failure.message << "\n";
        return k_exit_failed;
    } catch (const UsageError& usage) {
        std::cerr << "hfsketch bench: " << usage.message << "\n";
        return k_exit_usage;
    }

    std::cout << "GL: " << context->describe() << "\nMachine: " << machine << "\n\n"
              << table(rows, arguments) << "\nTargets (issue 5: this machine, 600x600, strokes):\n"
              << targets(rows);
    std::vector<std::string> model_items;
    for (const ModelRow& row : rows) {
        model_items.push_back(model_json(row));
    }
    const std::string json =
        JsonObject()
            .add_string("started", started)
            .add_string("finished", utc_now())
            .add("machine", machine)
            .add("settings", JsonObject()
                                 .add_string("size", arguments.size)
                                 .add_string("styles", arguments.styles)
                                 .add_number("runs", arguments.runs, 0)
                                 .add_number("warmup", arguments.warmup, 0)
                                 .add_number("command_runs", arguments.command_runs, 0)
                                 .add_number("search_size", arguments.search_size, 0)
                                 .add_string("lipschitz", arguments.lipschitz)
                                 .add_number("agreement", arguments.agreement, 4)
                                 .add_number("time_cap_s", arguments.time_cap)
                                 .add_number("cpu_size", arguments.cpu_size, 0)
                                 .str())
            .add("models", json_array(model_items))
            .str() +
        "\n";
    if (!write_file_atomically(arguments.json, json, error)) {
        std::cerr << "hfsketch bench: " << error << "\n";
        return k_exit_failed;
    }
    return 0;
}

} // namespace hf::tool
