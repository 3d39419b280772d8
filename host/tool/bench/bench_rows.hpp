#pragma once
// What `hfsketch bench` measures: one row per model, one per model and style.

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hf::tool::bench {

/// Why the benchmark stopped (a model that does not compile, a render or a command that
/// failed): a plain sentence.
struct BenchFailure {
    std::string message;
};

/// Evaluations of the field per image pixel and the fraction of pixels that hit.
struct Counts {
    double points_per_pixel = 0;
    double intervals_per_pixel = 0;
    double hit_fraction = 0;
};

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
    /// What the CPU reference evaluated: "tape" or "tree" (its timed choice).
    std::string cpu_evaluation;
    /// The paper's marching at L* (when found): frame ms at the full size, measured or scaled
    /// from the search size, and its counts.
    bool paper_measured = false;
    double paper_frame_ms = NAN;
    Counts paper_counts;
    /// Pixel rays of that frame llvmpipe cut short (the time is then a lower bound).
    long long paper_cut_short = 0;
};

/// One render of the paper's marching at one Lipschitz value, at the search size.
struct LipschitzTry {
    double lipschitz = 0;
    double agreement = 0;
    double ms = 0;
    Counts counts;
    /// Pixel rays llvmpipe cut short; the try then ran on the CPU reference.
    long long gpu_cut_short = 0;
    bool on_cpu = false;
};

/// Everything measured on one model.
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

} // namespace hf::tool::bench
