#pragma once
// The drawing order of --svg's pen paths: short pen travel between them.

#include <vector>

#include "host/render/line_paths.hpp"

namespace hf::render {

/// Reorders `paths` greedily for a pen plotter: from the top-left corner (0, 0), the pen always
/// draws next the path with the endpoint nearest to where it is (reversed when that is its last
/// point) and moves to its other end: a nearest-neighbour tour, not the shortest one, in
/// O(n^2) for n paths.
void order_paths(std::vector<LinePath>& paths);

/// The pen's travel between the paths in their order, from (0, 0): the sum of the distances
/// from each path's last point to the next one's first.
double pen_travel(const std::vector<LinePath>& paths);

} // namespace hf::render
