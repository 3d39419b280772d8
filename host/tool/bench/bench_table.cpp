#include "host/tool/bench/bench_table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "host/tool/bench/measures.hpp"

namespace hf::tool::bench {

namespace {

/// The targets of issue 5 (this machine, llvmpipe, 600x600, strokes).
constexpr double k_target_tiger_frame_ms = 250;
constexpr double k_target_tiger_command_ms = 1500;
constexpr double k_target_sphere_frame_ms = 15;
constexpr double k_target_evaluation_ratio = 10;

} // namespace

std::string number(double value, int digits) {
    if (!std::isfinite(value)) {
        return "null";
    }
    char text[48];
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    return text;
}

std::string lipschitz_text(const ModelRow& row) {
    if (row.paper_lipschitz) {
        return number(*row.paper_lipschitz, 0);
    }
    return row.search_capped ? "capped" : "none";
}

std::string table(const std::vector<ModelRow>& rows, const BenchArguments& arguments) {
    std::ostringstream out;
    out << "| model | style | GPU frame ms | of it marching | points/px | intervals/px | "
           "compile ms | command ms cold / warm | CPU ref ms | paper L | paper frame ms | "
           "evals/px paper / ours | evals ratio | x paper | x CPU |\n";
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
                << " | " << number(style.cpu_ms_scaled, 0)
                << (style.cpu_evaluation.empty() ? "" : " " + style.cpu_evaluation) << " | "
                << lipschitz_text(row) << " | " << paper_frame << " | "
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
           "strokes, lines and composite. points/px, intervals/px: field evaluations at points "
           "and over boxes per image pixel (tiles and block centres included), at the full size. "
           "compile: linking the programs plus the first full-size frame minus a later one "
           "(llvmpipe compiles the shaders at the first draw), with the driver's shader cache "
           "off. command: the whole `hfsketch render MODEL -o OUT.png --style S` (median of "
        << arguments.command_runs
        << "), cold: the shader cache off, warm: on and filled by a run before. CPU ref: the "
           "CPU reference (interval marching, on the evaluator it chose: tape or tree) at "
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

} // namespace hf::tool::bench
