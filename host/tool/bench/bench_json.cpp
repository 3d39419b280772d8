#include "host/tool/bench/bench_json.hpp"

#include <cmath>

#include "host/tool/bench/measures.hpp"

namespace hf::tool::bench {

namespace {

Json counts_json(const Counts& counts) {
    return {{"points_per_pixel", json_number(counts.points_per_pixel)},
            {"intervals_per_pixel", json_number(counts.intervals_per_pixel)},
            {"hit_fraction", json_number(counts.hit_fraction, 5)}};
}

Json milliseconds_json(const std::vector<double>& values) {
    Json list = Json::array();
    for (double ms : values) {
        list.push_back(json_number(ms));
    }
    return list;
}

Json try_json(const LipschitzTry& attempt) {
    return {{"lipschitz", json_number(attempt.lipschitz)},
            {"agreement", json_number(attempt.agreement, 6)},
            {"ms", json_number(attempt.ms)},
            {"counts", counts_json(attempt.counts)},
            {"gpu_cut_short", attempt.gpu_cut_short},
            {"on_cpu", attempt.on_cpu}};
}

Json style_json(const ModelRow& row, const StyleRow& style) {
    const double ours = style.counts.points_per_pixel + style.counts.intervals_per_pixel;
    const bool paper = row.paper_lipschitz.has_value();
    Json passes = Json::object();
    for (const auto& [name, ms] : style.pass_ms) {
        passes[name] = json_number(ms);
    }
    Json paper_json = nullptr;
    if (paper) {
        paper_json = {{"lipschitz", json_number(*row.paper_lipschitz)},
                      {"frame_ms", json_number(style.paper_frame_ms)},
                      {"frame_measured", style.paper_measured},
                      {"frame_cut_short", style.paper_cut_short},
                      {"counts", counts_json(style.paper_counts)}};
    }
    const Json ratios = {
        {"paper_evaluations_over_ours_at_search_size",
         json_number(paper ? paper_search_evaluations(row) / our_search_evaluations(row) : NAN)},
        {"paper_evaluations_over_ours_at_full_size",
         json_number(paper ? style.paper_counts.points_per_pixel / ours : NAN)},
        {"paper_frame_over_ours", json_number(paper ? style.paper_frame_ms / style.frame_ms : NAN)},
        {"cpu_over_gpu", json_number(style.cpu_ms_scaled / style.frame_ms)},
        {"compile_over_command_cold", json_number(row.compile_ms / style.command_ms)}};
    return {{"style", style.style},
            {"frame_ms_median", json_number(style.frame_ms)},
            {"frame_ms_min", json_number(style.frame_ms_min)},
            {"frame_ms", milliseconds_json(style.frames)},
            {"pass_ms_median", passes},
            {"counts", counts_json(style.counts)},
            {"command_cold_ms_median", json_number(style.command_ms)},
            {"command_cold_ms", milliseconds_json(style.commands)},
            {"command_warm_ms_median", json_number(style.command_warm_ms)},
            {"command_warm_ms", milliseconds_json(style.commands_warm)},
            {"cpu_reference",
             {{"ms", json_number(style.cpu_ms)},
              {"ms_scaled_to_full_size", json_number(style.cpu_ms_scaled)},
              {"evaluation", style.cpu_evaluation},
              {"counts", counts_json(style.cpu_counts)}}},
            {"paper", paper_json},
            {"ratios", ratios}};
}

} // namespace

Json model_json(const ModelRow& row) {
    Json tries = Json::array();
    for (const LipschitzTry& attempt : row.tries) {
        tries.push_back(try_json(attempt));
    }
    Json styles = Json::array();
    for (const StyleRow& style : row.styles) {
        styles.push_back(style_json(row, style));
    }
    return {{"model", row.name},
            {"path", row.path},
            {"link_ms", json_number(row.link_ms)},
            {"first_frame_ms", json_number(row.first_frame_ms)},
            {"compile_ms", json_number(row.compile_ms)},
            {"dense_reference",
             {{"ms", json_number(row.dense_ms)}, {"counts", counts_json(row.dense_counts)}}},
            {"default_marching_at_search_size", counts_json(row.search_counts)},
            {"lipschitz_search", tries},
            {"paper_lipschitz", row.paper_lipschitz ? json_number(*row.paper_lipschitz) : Json()},
            {"search_capped", row.search_capped},
            {"styles", styles}};
}

Json bench_json(const std::string& started, const std::string& finished, const Json& machine,
                const BenchArguments& arguments, const std::vector<ModelRow>& rows) {
    Json models = Json::array();
    for (const ModelRow& row : rows) {
        models.push_back(model_json(row));
    }
    return {{"started", started},
            {"finished", finished},
            {"machine", machine},
            {"settings",
             {{"size", arguments.size},
              {"styles", arguments.styles},
              {"runs", arguments.runs},
              {"warmup", arguments.warmup},
              {"command_runs", arguments.command_runs},
              {"search_size", arguments.search_size},
              {"lipschitz", arguments.lipschitz},
              {"agreement", json_number(arguments.agreement, 4)},
              {"time_cap_s", json_number(arguments.time_cap)},
              {"cpu_size", arguments.cpu_size}}},
            {"models", models}};
}

} // namespace hf::tool::bench
