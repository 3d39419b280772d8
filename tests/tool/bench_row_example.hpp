#pragma once
// A model row of `hfsketch bench` with round numbers, for the tests of its table and JSON.

#include "host/tool/bench/bench_rows.hpp"

namespace hf::tool::test {

/// The sphere in strokes: a 20 ms frame (12 of it marching), compile 900 ms, command 1800 ms,
/// CPU 400 ms; the paper's marching at L = 10 (when `paper_found`), 60 ms and twice our
/// evaluations at the search size.
inline bench::ModelRow model_row(bool paper_found) {
    bench::ModelRow row;
    row.name = "sphere";
    row.path = "models/sphere.hf";
    row.compile_ms = 900;
    row.search_counts = {10, 5, 0.5};
    bench::LipschitzTry attempt;
    attempt.lipschitz = 10;
    attempt.agreement = 0.9995;
    attempt.counts = {30, 0, 0.5};
    row.tries.push_back(attempt);
    if (paper_found) {
        row.paper_lipschitz = 10;
    }
    bench::StyleRow style;
    style.style = "strokes";
    style.frame_ms = 20;
    style.frames = {19.5, 20, 21};
    style.pass_ms = {{"tiles", 2}, {"pixels", 10}, {"strokes", 8}};
    style.counts = {9.6, 4.3, 0.5};
    style.command_ms = 1800;
    style.commands = {1800};
    style.command_warm_ms = 700;
    style.commands_warm = {700};
    style.cpu_ms_scaled = 400;
    style.cpu_evaluation = "tape";
    style.paper_frame_ms = 60;
    style.paper_measured = true;
    style.paper_counts = {40, 0, 0.5};
    row.styles.push_back(style);
    return row;
}

} // namespace hf::tool::test
