#include "host/tool/bench/lipschitz_search.hpp"

#include <iostream>
#include <optional>

#include "hf2glsl/model_info.hpp"
#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/stopwatch.hpp"
#include "host/tool/bench/bench_render.hpp"
#include "host/tool/bench/bench_table.hpp"
#include "host/tool/bench/measures.hpp"

namespace hf::tool::bench {

void search_lipschitz(const BenchArguments& arguments, render::GpuRenderer& renderer,
                      const CompileResult& model, ModelRow& row) {
    using render::Clock;
    using render::milliseconds_since;
    const std::string search_size =
        std::to_string(arguments.search_size) + "x" + std::to_string(arguments.search_size);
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
    row.search_counts = counts_of(gpu_render(renderer, options));

    const std::optional<std::vector<double>> values = parse_number_list(arguments.lipschitz, error);
    for (double lipschitz : values.value_or(std::vector<double>{})) {
        options.marching = render::Marching::Lipschitz;
        options.lipschitz = lipschitz;
        start = Clock::now();
        render::RenderResult result = gpu_render(renderer, options);
        LipschitzTry attempt;
        attempt.lipschitz = lipschitz;
        attempt.ms = milliseconds_since(start);
        if (result.stats.cut_short > 0) {
            // llvmpipe's loop limit ended some rays: their hits are not known. The CPU
            // reference runs the same marching to the end.
            attempt.gpu_cut_short = result.stats.cut_short;
            start = Clock::now();
            result = render::render_cpu(model, options);
            attempt.on_cpu = true;
            attempt.ms = milliseconds_since(start);
        }
        attempt.agreement = mask_agreement(result.hit_mask, dense->hit_mask);
        attempt.counts = counts_of(result);
        row.tries.push_back(attempt);
        std::cerr << "  lipschitz " << lipschitz << ": agreement " << number(attempt.agreement, 5)
                  << ", " << number(attempt.ms, 0) << " ms at " << search_size
                  << (attempt.on_cpu ? " on the CPU (cut short on the GPU)" : "") << "\n";
        if (attempt.agreement >= arguments.agreement) {
            row.paper_lipschitz = lipschitz;
            return;
        }
        if (attempt.ms > 1000.0 * arguments.time_cap) {
            row.search_capped = true;
            return;
        }
    }
}

} // namespace hf::tool::bench
