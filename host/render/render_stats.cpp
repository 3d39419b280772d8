#include <algorithm>

#include "host/render/image.hpp"

namespace hf::render {

void add_region_stats(RenderStats& total, const RenderStats& part) {
    total.pixels += part.pixels;
    total.hits += part.hits;
    total.rays += part.rays;
    total.total_steps += part.total_steps;
    total.mean_steps =
        total.rays > 0 ? static_cast<double>(total.total_steps) / static_cast<double>(total.rays)
                       : 0.0;
    total.max_steps = std::max(total.max_steps, part.max_steps);
    total.field_evaluations += part.field_evaluations;
    total.interval_evaluations += part.interval_evaluations;
    total.cut_short += part.cut_short;
    total.pixel_draws = std::max(total.pixel_draws, part.pixel_draws);
    total.megapixel_draws = std::max(total.megapixel_draws, part.megapixel_draws);
    total.evaluation = part.evaluation;
    total.tape_instructions = part.tape_instructions;
    total.tile_tape_instructions += part.tile_tape_instructions;
    total.tape_tiles += part.tape_tiles;
    for (const auto& timing : part.pass_ms) {
        auto same = std::find_if(total.pass_ms.begin(), total.pass_ms.end(),
                                 [&](const auto& entry) { return entry.first == timing.first; });
        if (same == total.pass_ms.end()) {
            total.pass_ms.push_back(timing);
        } else {
            same->second += timing.second;
        }
    }
}

} // namespace hf::render
