#include "host/render/path_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace hf::render {

namespace {

double distance(glm::dvec2 a, glm::dvec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

} // namespace

void order_paths(std::vector<LinePath>& paths) {
    std::vector<LinePath> ordered;
    ordered.reserve(paths.size());
    std::vector<bool> drawn(paths.size(), false);
    glm::dvec2 pen(0.0);
    for (std::size_t n = 0; n < paths.size(); ++n) {
        std::size_t best = 0;
        bool reverse = false;
        double best_distance = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < paths.size(); ++k) {
            if (drawn[k]) {
                continue;
            }
            const double to_first = distance(pen, paths[k].points.front());
            const double to_last = distance(pen, paths[k].points.back());
            if (std::min(to_first, to_last) < best_distance) {
                best = k;
                reverse = to_last < to_first;
                best_distance = std::min(to_first, to_last);
            }
        }
        drawn[best] = true;
        ordered.push_back(std::move(paths[best]));
        if (reverse) {
            std::reverse(ordered.back().points.begin(), ordered.back().points.end());
        }
        pen = ordered.back().points.back();
    }
    paths = std::move(ordered);
}

double pen_travel(const std::vector<LinePath>& paths) {
    double travel = 0;
    glm::dvec2 pen(0.0);
    for (const LinePath& path : paths) {
        travel += distance(pen, path.points.front());
        pen = path.points.back();
    }
    return travel;
}

} // namespace hf::render
