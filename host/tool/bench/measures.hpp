#pragma once
// The numbers `hfsketch bench` derives from renders: medians, frame times, hit-mask agreement,
// evaluation counts.

#include <cstdint>
#include <vector>

#include "host/render/image.hpp"
#include "host/tool/bench/bench_rows.hpp"

namespace hf::tool::bench {

/// Median of `values`; 0 when there are none.
double median(std::vector<double> values);

/// Milliseconds of the drawing passes of a render (every pass but the read-back and the
/// outlines, which the viewer does not do; "context" and "shaders" are not in a frame).
double frame_ms(const render::RenderStats& stats);

/// Fraction of pixels where two hit masks agree; 0 when their sizes differ or they are empty.
double mask_agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

/// The evaluations per pixel and the hit fraction of a render.
Counts counts_of(const render::RenderResult& result);

/// Median milliseconds of the passes that march rays (tiles, mega-pixels, pixels).
double marching_ms(const StyleRow& style);

/// Evaluations per pixel at the search size of the paper's marching at L* (the last try).
double paper_search_evaluations(const ModelRow& row);

/// Evaluations per pixel at the search size of our marching (points and intervals).
double our_search_evaluations(const ModelRow& row);

} // namespace hf::tool::bench
