#pragma once
// Runs a job per row on a few threads, each with its own hf::Evaluator.

#include <functional>

#include "hf2glsl/evaluator.hpp"

namespace hf::render {

/// Evaluations made by a parallel job: at points (Evaluator::evaluation_count) and over boxes
/// (Evaluator::interval_count).
struct EvaluationCounts {
    long long points = 0;
    long long intervals = 0;
};

/// Thread count for a request: `threads` when positive, else one per core (at least 1).
int resolve_thread_count(int threads);

/// Calls `job(evaluator, row)` once for every row in [0, rows) on `threads` threads (at most
/// `rows`). Each thread works with its own copy of `prototype`; rows are handed out in order
/// from a shared counter, so the result is the same for any thread count as long as `job`
/// writes only its own row's outputs. Returns the evaluations made by all copies.
EvaluationCounts parallel_rows(int rows, int threads, const hf::Evaluator& prototype,
                        const std::function<void(hf::Evaluator&, int)>& job);

} // namespace hf::render
