#include "host/render/line_paths.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace hf::render {

namespace {

// The 8 neighbours in Zhang-Suen's order P2..P9: north, then clockwise.
constexpr std::array<int, 8> k_dx = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr std::array<int, 8> k_dy = {-1, -1, 0, 1, 1, 1, 0, -1};
// Farthest search for a pixel without ink (the widest line is 16 pixels, --line-width).
constexpr int k_max_reach = 24;

class Grid {
  public:
    Grid(std::vector<std::uint8_t> cells, int width, int height)
        : cells_(std::move(cells)), width_(width), height_(height) {}

    bool at(int i, int j) const {
        return i >= 0 && j >= 0 && i < width_ && j < height_ && cells_[index(i, j)] != 0;
    }
    void clear(int i, int j) { cells_[index(i, j)] = 0; }
    std::size_t index(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(i);
    }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    std::vector<std::uint8_t> cells_;
    int width_;
    int height_;
};

/// Zhang and Suen's thinning ("A fast parallel algorithm for thinning digital patterns", 1984):
/// peels boundary pixels in two alternating sub-iterations until none goes.
void thin(Grid& grid) {
    bool changed = true;
    std::vector<std::pair<int, int>> peel;
    while (changed) {
        changed = false;
        for (int step = 0; step < 2; ++step) {
            peel.clear();
            for (int j = 0; j < grid.height(); ++j) {
                for (int i = 0; i < grid.width(); ++i) {
                    if (!grid.at(i, j)) {
                        continue;
                    }
                    std::array<bool, 8> p{};
                    int count = 0;
                    for (int k = 0; k < 8; ++k) {
                        p[k] = grid.at(i + k_dx[k], j + k_dy[k]);
                        count += p[k] ? 1 : 0;
                    }
                    int transitions = 0;
                    for (int k = 0; k < 8; ++k) {
                        transitions += (!p[k] && p[(k + 1) % 8]) ? 1 : 0;
                    }
                    // p[0] north, p[2] east, p[4] south, p[6] west.
                    const bool first = step == 0
                                           ? !(p[0] && p[2] && p[4]) && !(p[2] && p[4] && p[6])
                                           : !(p[0] && p[2] && p[6]) && !(p[0] && p[4] && p[6]);
                    if (count >= 2 && count <= 6 && transitions == 1 && first) {
                        peel.emplace_back(i, j);
                    }
                }
            }
            for (const auto& [i, j] : peel) {
                grid.clear(i, j);
            }
            changed = changed || !peel.empty();
        }
    }
}

/// The skeleton's neighbours of (i, j) that a path steps to: the 4-neighbours, and the diagonal
/// ones not reached through a 4-neighbour as well (no triangles, so a run has degree 2).
std::vector<int> steps_from(const Grid& skeleton, int i, int j) {
    std::vector<int> steps;
    for (int k = 0; k < 8; ++k) {
        if (!skeleton.at(i + k_dx[k], j + k_dy[k])) {
            continue;
        }
        if (k % 2 == 1) {
            const int before = k - 1;
            const int after = (k + 1) % 8;
            if (skeleton.at(i + k_dx[before], j + k_dy[before]) ||
                skeleton.at(i + k_dx[after], j + k_dy[after])) {
                continue;
            }
        }
        steps.push_back(k);
    }
    return steps;
}

/// Distance from `point` to the nearest pixel centre without ink (outside the image has none).
double distance_to_blank(const Grid& ink, glm::dvec2 point) {
    const int ci = static_cast<int>(std::floor(point.x));
    const int cj = static_cast<int>(std::floor(point.y));
    double best = k_max_reach;
    for (int dj = -k_max_reach; dj <= k_max_reach; ++dj) {
        for (int di = -k_max_reach; di <= k_max_reach; ++di) {
            const int i = ci + di;
            const int j = cj + dj;
            if (ink.at(i, j)) {
                continue;
            }
            const glm::dvec2 centre(i + 0.5, j + 0.5);
            best = std::min(best, std::hypot(centre.x - point.x, centre.y - point.y));
        }
    }
    return best;
}

/// The centroid of the ink pixel centres within `radius` of `point`.
glm::dvec2 ink_centroid(const Grid& ink, glm::dvec2 point, double radius) {
    const int reach = static_cast<int>(std::ceil(radius));
    const int ci = static_cast<int>(std::floor(point.x));
    const int cj = static_cast<int>(std::floor(point.y));
    glm::dvec2 sum(0.0);
    int count = 0;
    for (int j = cj - reach; j <= cj + reach; ++j) {
        for (int i = ci - reach; i <= ci + reach; ++i) {
            const glm::dvec2 centre(i + 0.5, j + 0.5);
            if (ink.at(i, j) && std::hypot(centre.x - point.x, centre.y - point.y) <= radius) {
                sum += centre;
                ++count;
            }
        }
    }
    return count > 0 ? sum / static_cast<double>(count) : point;
}

/// The area in which a straight band of width w, centred on a disc's centre, crosses the disc
/// of radius r >= w / 2.
double band_in_disc(double w, double r) {
    const double h = w / 2.0;
    return 2.0 * (h * std::sqrt(r * r - h * h) + r * r * std::asin(h / r));
}

/// The width of the ink line through `point`, d from the nearest pixel centre without ink: the
/// width of the straight band that crosses a disc of radius R = d + 1 around the point in as
/// much area as the ink inside it (a disc just wider than the line, so that the lines beside it
/// stay out). Pixels count with the share of them inside the disc (clamp(R + 0.5 - distance, 0,
/// 1)), so that the estimate does not jump with the point's position on the grid.
double ink_width(const Grid& ink, glm::dvec2 point, double d) {
    const double radius = d + 1.0;
    const int reach = static_cast<int>(std::ceil(radius + 0.5));
    const int ci = static_cast<int>(std::floor(point.x));
    const int cj = static_cast<int>(std::floor(point.y));
    double area = 0;
    for (int j = cj - reach; j <= cj + reach; ++j) {
        for (int i = ci - reach; i <= ci + reach; ++i) {
            if (ink.at(i, j)) {
                const double distance = std::hypot(i + 0.5 - point.x, j + 0.5 - point.y);
                area += std::clamp(radius + 0.5 - distance, 0.0, 1.0);
            }
        }
    }
    // band_in_disc grows with w: bisect for the w that gives `area`.
    double lo = 0.0;
    double hi = 2.0 * radius;
    for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        (band_in_disc(mid, radius) < area ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Moves the points of `path` to the centre of the ink and sets its width: the median of
/// ink_width over its points, at least 1.
void centre_on_ink(const Grid& ink, LinePath& path) {
    std::vector<double> widths;
    for (glm::dvec2& point : path.points) {
        point = ink_centroid(ink, point, distance_to_blank(ink, point) + 0.5);
        widths.push_back(std::max(1.0, ink_width(ink, point, distance_to_blank(ink, point))));
    }
    const auto middle = widths.begin() + static_cast<std::ptrdiff_t>(widths.size() / 2);
    std::nth_element(widths.begin(), middle, widths.end());
    path.width = *middle;
}

} // namespace

std::vector<LinePath> trace_line_paths(const std::vector<std::uint8_t>& ink_mask, int width,
                                       int height) {
    if (ink_mask.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
        return {}; // no ink known (a RenderResult made by hand)
    }
    const Grid ink(ink_mask, width, height);
    Grid skeleton = ink;
    thin(skeleton);
    // Steps already walked, per pixel and direction.
    std::vector<std::uint8_t> walked(
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    auto centre = [](int i, int j) { return glm::dvec2(i + 0.5, j + 0.5); };
    auto mark = [&](int i, int j, int k) {
        walked[skeleton.index(i, j)] |= static_cast<std::uint8_t>(1u << k);
        const int back = (k + 4) % 8;
        walked[skeleton.index(i + k_dx[k], j + k_dy[k])] |= static_cast<std::uint8_t>(1u << back);
    };
    auto is_walked = [&](int i, int j, int k) {
        return (walked[skeleton.index(i, j)] & (1u << k)) != 0;
    };
    // Walks from (i, j) along step k until an end, a junction or a step already walked.
    auto walk = [&](int i, int j, int k) {
        LinePath path;
        path.points.push_back(centre(i, j));
        while (true) {
            mark(i, j, k);
            i += k_dx[k];
            j += k_dy[k];
            path.points.push_back(centre(i, j));
            const std::vector<int> steps = steps_from(skeleton, i, j);
            if (steps.size() != 2) {
                break;
            }
            const int next = is_walked(i, j, steps[0]) ? steps[1] : steps[0];
            if (is_walked(i, j, next)) {
                break; // a loop closed
            }
            k = next;
        }
        return path;
    };

    std::vector<LinePath> paths;
    // Runs from ends and junctions first, then the loops that have none.
    for (int pass = 0; pass < 2; ++pass) {
        for (int j = 0; j < height; ++j) {
            for (int i = 0; i < width; ++i) {
                if (!skeleton.at(i, j)) {
                    continue;
                }
                const std::vector<int> steps = steps_from(skeleton, i, j);
                if (pass == 0 && steps.empty()) {
                    paths.push_back(LinePath{{centre(i, j)}, 1.0});
                    continue;
                }
                if (pass == 0 && steps.size() == 2) {
                    continue;
                }
                for (int k : steps) {
                    if (!is_walked(i, j, k)) {
                        paths.push_back(walk(i, j, k));
                    }
                }
            }
        }
    }
    for (LinePath& path : paths) {
        centre_on_ink(ink, path);
    }
    return paths;
}

} // namespace hf::render
