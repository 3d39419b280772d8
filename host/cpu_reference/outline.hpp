#pragma once
// The silhouette outline (RenderResult::outlines): the boundary of the hit mask traced as closed
// polylines.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace hf::render {

/// Traces the boundary between hit and non-hit pixels (`hit` is row-major width x height,
/// non-zero = hit; outside the image counts as non-hit) along pixel edges, as closed polylines
/// in pixel coordinates (corners at integers, y down). Each polyline ends with its first point
/// repeated; collinear points are dropped. Outer boundaries run clockwise on screen, holes
/// counter-clockwise; diagonal neighbours are kept apart (4-connected hit regions).
std::vector<std::vector<glm::dvec2>> trace_outlines(const std::vector<std::uint8_t>& hit, int width,
                                                    int height);

} // namespace hf::render
