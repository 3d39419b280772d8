#include "host/cpu_reference/outline.hpp"

#include <array>
#include <cstddef>

namespace hf::render {

namespace {

// Directions on screen: 0 right (+x), 1 down (+y), 2 left, 3 up. A right turn is d + 1.
constexpr std::array<int, 4> k_dx{1, 0, -1, 0};
constexpr std::array<int, 4> k_dy{0, 1, 0, -1};

struct Edge {
    int x = 0; ///< start corner
    int y = 0;
    int direction = 0;
};

class BoundaryEdges {
  public:
    BoundaryEdges(const std::vector<std::uint8_t>& hit, int width, int height)
        : hit_(hit), width_(width), height_(height),
          out_(static_cast<std::size_t>(width + 1) * static_cast<std::size_t>(height + 1),
               {-1, -1}) {
        for (int j = 0; j < height; ++j) {
            for (int i = 0; i < width; ++i) {
                if (!is_hit(i, j)) {
                    continue;
                }
                // The hit pixel stays on the right of each edge (clockwise on screen).
                if (!is_hit(i, j - 1)) {
                    add({i, j, 0});
                }
                if (!is_hit(i + 1, j)) {
                    add({i + 1, j, 1});
                }
                if (!is_hit(i, j + 1)) {
                    add({i + 1, j + 1, 2});
                }
                if (!is_hit(i - 1, j)) {
                    add({i, j + 1, 3});
                }
            }
        }
        used_.assign(edges_.size(), false);
    }

    std::vector<std::vector<glm::dvec2>> trace() {
        std::vector<std::vector<glm::dvec2>> loops;
        for (std::size_t start = 0; start < edges_.size(); ++start) {
            if (used_[start]) {
                continue;
            }
            loops.push_back(follow(static_cast<int>(start)));
        }
        return loops;
    }

  private:
    bool is_hit(int i, int j) const {
        return i >= 0 && j >= 0 && i < width_ && j < height_ &&
               hit_[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
                    static_cast<std::size_t>(i)] != 0;
    }

    std::size_t corner(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_ + 1) +
               static_cast<std::size_t>(x);
    }

    void add(Edge edge) {
        std::array<int, 2>& slots = out_[corner(edge.x, edge.y)];
        slots[slots[0] < 0 ? 0 : 1] = static_cast<int>(edges_.size());
        edges_.push_back(edge);
    }

    /// The unused edge leaving corner (x, y), preferring a right turn, then straight, then
    /// left relative to `direction`; -1 when none is left.
    int next_edge(int x, int y, int direction) const {
        const std::array<int, 2>& slots = out_[corner(x, y)];
        for (int turn : {1, 0, 3}) {
            int wanted = (direction + turn) % 4;
            for (int index : slots) {
                if (index >= 0 && !used_[static_cast<std::size_t>(index)] &&
                    edges_[static_cast<std::size_t>(index)].direction == wanted) {
                    return index;
                }
            }
        }
        return -1;
    }

    std::vector<glm::dvec2> follow(int start) {
        std::vector<glm::dvec2> points;
        int index = start;
        int previous_direction = -1;
        while (index >= 0) {
            used_[static_cast<std::size_t>(index)] = true;
            const Edge& edge = edges_[static_cast<std::size_t>(index)];
            if (edge.direction != previous_direction) {
                points.emplace_back(edge.x, edge.y);
            }
            previous_direction = edge.direction;
            index =
                next_edge(edge.x + k_dx[static_cast<std::size_t>(edge.direction)],
                          edge.y + k_dy[static_cast<std::size_t>(edge.direction)], edge.direction);
        }
        // The first point is a corner unless the loop ends going the same way it started.
        if (points.size() > 1 &&
            edges_[static_cast<std::size_t>(start)].direction == previous_direction) {
            points.erase(points.begin());
        }
        points.push_back(points.front());
        return points;
    }

    const std::vector<std::uint8_t>& hit_;
    int width_;
    int height_;
    std::vector<Edge> edges_;
    std::vector<std::array<int, 2>> out_;
    std::vector<bool> used_;
};

} // namespace

std::vector<std::vector<glm::dvec2>> trace_outlines(const std::vector<std::uint8_t>& hit, int width,
                                                    int height) {
    return BoundaryEdges(hit, width, height).trace();
}

} // namespace hf::render
