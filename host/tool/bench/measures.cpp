#include "host/tool/bench/measures.hpp"

#include <algorithm>

namespace hf::tool::bench {

double median(std::vector<double> values) {
    if (values.empty()) {
        return 0;
    }
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double frame_ms(const render::RenderStats& stats) {
    double sum = 0;
    for (const auto& [name, ms] : stats.pass_ms) {
        if (name != "readback" && name != "outlines" && name != "context" && name != "shaders") {
            sum += ms;
        }
    }
    return sum;
}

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

Counts counts_of(const render::RenderResult& result) {
    const double pixels = static_cast<double>(std::max<long long>(result.stats.pixels, 1));
    Counts counts;
    counts.points_per_pixel = static_cast<double>(result.stats.field_evaluations) / pixels;
    counts.intervals_per_pixel = static_cast<double>(result.stats.interval_evaluations) / pixels;
    counts.hit_fraction = static_cast<double>(result.stats.hits) / pixels;
    return counts;
}

double marching_ms(const StyleRow& style) {
    double sum = 0;
    for (const auto& [name, ms] : style.pass_ms) {
        if (name == "tiles" || name == "megapixels" || name == "pixels") {
            sum += ms;
        }
    }
    return sum;
}

double paper_search_evaluations(const ModelRow& row) {
    return row.tries.back().counts.points_per_pixel;
}

double our_search_evaluations(const ModelRow& row) {
    return row.search_counts.points_per_pixel + row.search_counts.intervals_per_pixel;
}

} // namespace hf::tool::bench
