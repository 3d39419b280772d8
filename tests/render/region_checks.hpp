#pragma once
// Checks of region renders against the whole render (issue 17, posters): a region holds the
// whole picture's values at its pixels byte for byte, and the regions of a tiling together hold
// its strokes and counters. For the CPU reference (region_render_test.cpp) and the GPU renderer.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/cpu_reference/outline.hpp"
#include "host/render/image.hpp"
#include "host/render/image_region.hpp"

namespace hf::render::test {

namespace region_detail {

inline std::string describe(const ImageRegion& region) {
    std::ostringstream text;
    text << "region " << region.width << "x" << region.height << " at (" << region.x << ", "
         << region.y << ")";
    return text.str();
}

/// Compares the values of `part` (row-major over `region`) with those of `whole` (row-major
/// over a `whole_width` wide image) at the region's pixels, bit for bit; appends what differs
/// to `failures`.
template <class T>
void compare_channel(const char* name, const std::vector<T>& whole, int whole_width,
                     const std::vector<T>& part, const ImageRegion& region,
                     std::ostringstream& failures) {
    if (part.size() != region.pixel_count()) {
        failures << "\n  " << name << ": " << part.size() << " values, the region has "
                 << region.pixel_count() << " pixels";
        return;
    }
    const std::size_t whole_height =
        whole_width > 0 ? whole.size() / static_cast<std::size_t>(whole_width) : 0;
    if (region.right() > whole_width || static_cast<std::size_t>(region.bottom()) > whole_height) {
        failures << "\n  " << name << ": the region is not inside the whole's " << whole_width
                 << "x" << whole_height << " values";
        return;
    }
    std::size_t differ = 0;
    int first_x = 0;
    int first_y = 0;
    for (int y = 0; y < region.height; ++y) {
        for (int x = 0; x < region.width; ++x) {
            const T& a = part[static_cast<std::size_t>(y) * static_cast<std::size_t>(region.width) +
                              static_cast<std::size_t>(x)];
            const T& b = whole[static_cast<std::size_t>(region.y + y) *
                                   static_cast<std::size_t>(whole_width) +
                               static_cast<std::size_t>(region.x + x)];
            if (std::memcmp(&a, &b, sizeof(T)) != 0) {
                if (differ == 0) {
                    first_x = x;
                    first_y = y;
                }
                ++differ;
            }
        }
    }
    if (differ == 0) {
        return;
    }
    const std::size_t k =
        static_cast<std::size_t>(first_y) * static_cast<std::size_t>(region.width) +
        static_cast<std::size_t>(first_x);
    const std::size_t kw =
        static_cast<std::size_t>(region.y + first_y) * static_cast<std::size_t>(whole_width) +
        static_cast<std::size_t>(region.x + first_x);
    // Bytes print as characters; + makes them numbers.
    failures << "\n  " << name << ": " << differ << " of " << region.pixel_count()
             << " pixels differ, the first at (" << region.x + first_x << ", " << region.y + first_y
             << ") of the whole image: region " << +part[k] << ", whole " << +whole[kw];
}

} // namespace region_detail

/// Whether `part`, the render of `region`, has the whole render's image, hit_mask, line_ink
/// and hit_t at the region's pixels, byte for byte (hit_t bit for bit). On failure names each
/// channel that differs, how many pixels and the first of them.
inline ::testing::AssertionResult region_matches_whole(const RenderResult& whole,
                                                       const RenderResult& part,
                                                       const ImageRegion& region) {
    std::ostringstream failures;
    const int w = whole.image.width;
    if (part.image.width != region.width || part.image.height != region.height) {
        failures << "\n  image: " << part.image.width << "x" << part.image.height;
    }
    region_detail::compare_channel("image", whole.image.pixels, w, part.image.pixels, region,
                                   failures);
    region_detail::compare_channel("hit_mask", whole.hit_mask, w, part.hit_mask, region, failures);
    region_detail::compare_channel("line_ink", whole.line_ink, w, part.line_ink, region, failures);
    region_detail::compare_channel("hit_t", whole.hit_t, w, part.hit_t, region, failures);
    if (failures.str().empty()) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << region_detail::describe(region) << failures.str();
}

/// Whether `part`'s outlines are trace_outlines of its hit mask moved by (region.x, region.y)
/// (RenderResult of a region, cpu_renderer.hpp).
inline ::testing::AssertionResult region_outlines_match(const RenderResult& part,
                                                        const ImageRegion& region) {
    std::vector<std::vector<glm::dvec2>> expected =
        trace_outlines(part.hit_mask, region.width, region.height);
    for (std::vector<glm::dvec2>& outline : expected) {
        for (glm::dvec2& point : outline) {
            point += glm::dvec2(region.x, region.y);
        }
    }
    if (part.outlines == expected) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << region_detail::describe(region) << ": " << part.outlines.size()
           << " outlines, not the " << expected.size() << " of its hit mask moved to its corner";
}

/// The strokes and counters of the regions of a tiling, added region by region, for comparing
/// with the whole render's.
class RegionMerge {
  public:
    /// Adds the render of one region of the tiling.
    void add(const RenderResult& part) {
        strokes_.insert(strokes_.end(), part.strokes.begin(), part.strokes.end());
        add_region_stats(stats_, part.stats);
    }

    /// The strokes of every region added, sorted by (block_y, block_x), each block's in the
    /// order its region gave them: the whole render's order.
    std::vector<StrokeSegment> strokes() const {
        std::vector<StrokeSegment> sorted = strokes_;
        std::stable_sort(
            sorted.begin(), sorted.end(), [](const StrokeSegment& a, const StrokeSegment& b) {
                return a.block_y != b.block_y ? a.block_y < b.block_y : a.block_x < b.block_x;
            });
        return sorted;
    }

    /// add_region_stats of every region added.
    const RenderStats& stats() const { return stats_; }

  private:
    std::vector<StrokeSegment> strokes_;
    RenderStats stats_;
};

/// Whether two lists of strokes are the same, exactly (ends, grey and block), in order. On
/// failure gives the counts and the first stroke that differs.
inline ::testing::AssertionResult same_strokes(const std::vector<StrokeSegment>& whole,
                                               const std::vector<StrokeSegment>& merged) {
    const std::size_t common = std::min(whole.size(), merged.size());
    for (std::size_t k = 0; k < common; ++k) {
        const StrokeSegment& a = whole[k];
        const StrokeSegment& b = merged[k];
        if (a.from != b.from || a.to != b.to || a.grey != b.grey || a.block_x != b.block_x ||
            a.block_y != b.block_y) {
            return ::testing::AssertionFailure()
                   << "stroke " << k << " of " << whole.size() << " (whole) / " << merged.size()
                   << " (regions) differs: whole block (" << a.block_x << ", " << a.block_y
                   << ") from (" << a.from.x << ", " << a.from.y << "), regions block ("
                   << b.block_x << ", " << b.block_y << ") from (" << b.from.x << ", " << b.from.y
                   << ")";
        }
    }
    if (whole.size() != merged.size()) {
        return ::testing::AssertionFailure() << whole.size() << " strokes in the whole render, "
                                             << merged.size() << " in the regions";
    }
    return ::testing::AssertionSuccess();
}

/// Whether the counters that add_region_stats sums over a tiling (pixels, hits, rays,
/// total_steps, max_steps, mean_steps, field_evaluations, interval_evaluations) are the whole
/// render's, exactly. cut_short and the draw counts are left out: they tell how the GPU driver
/// cut the work, which differs between one draw and many.
inline ::testing::AssertionResult same_counters(const RenderStats& whole,
                                                const RenderStats& merged) {
    std::ostringstream failures;
    auto check = [&](const char* name, auto a, auto b) {
        if (a != b) {
            failures << "\n  " << name << ": whole " << a << ", regions " << b;
        }
    };
    check("pixels", whole.pixels, merged.pixels);
    check("hits", whole.hits, merged.hits);
    check("rays", whole.rays, merged.rays);
    check("total_steps", whole.total_steps, merged.total_steps);
    check("max_steps", whole.max_steps, merged.max_steps);
    check("mean_steps", whole.mean_steps, merged.mean_steps);
    check("field_evaluations", whole.field_evaluations, merged.field_evaluations);
    check("interval_evaluations", whole.interval_evaluations, merged.interval_evaluations);
    if (failures.str().empty()) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "counters differ:" << failures.str();
}

} // namespace hf::render::test
