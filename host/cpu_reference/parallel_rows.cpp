#include "host/cpu_reference/parallel_rows.hpp"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

namespace hf::render {

int resolve_thread_count(int threads) {
    if (threads > 0) {
        return threads;
    }
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

EvaluationCounts parallel_rows(int rows, int threads, const hf::Evaluator& prototype,
                        const std::function<void(hf::Evaluator&, int)>& job) {
    int count = std::max(1, std::min(resolve_thread_count(threads), rows));
    std::vector<std::unique_ptr<hf::Evaluator>> evaluators;
    EvaluationCounts before;
    for (int k = 0; k < count; ++k) {
        evaluators.push_back(std::make_unique<hf::Evaluator>(prototype));
        before.points += evaluators.back()->evaluation_count();
        before.intervals += evaluators.back()->interval_count();
    }
    std::atomic<int> next_row{0};
    auto worker = [&](hf::Evaluator& evaluator) {
        for (int row = next_row.fetch_add(1); row < rows; row = next_row.fetch_add(1)) {
            job(evaluator, row);
        }
    };
    if (count == 1) {
        worker(*evaluators[0]);
    } else {
        std::vector<std::thread> pool;
        for (int k = 0; k < count; ++k) {
            pool.emplace_back(worker, std::ref(*evaluators[static_cast<std::size_t>(k)]));
        }
        for (std::thread& thread : pool) {
            thread.join();
        }
    }
    EvaluationCounts counts;
    for (const std::unique_ptr<hf::Evaluator>& evaluator : evaluators) {
        counts.points += evaluator->evaluation_count();
        counts.intervals += evaluator->interval_count();
    }
    counts.points -= before.points;
    counts.intervals -= before.intervals;
    return counts;
}

} // namespace hf::render
