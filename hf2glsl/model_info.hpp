#pragma once
// What a renderer needs to know about a compiled model besides its code.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace hf {

/// An axis-aligned box.
struct Bbox {
    std::array<double, 3> min{-10, -10, -10};
    std::array<double, 3> max{10, 10, 10};
};

/// Metadata of the compiled object and the file's comment lines.
struct ModelInfo {
    /// Name of the chosen object, lower-case.
    std::string object;
    /// Length of the object's `a` array (the uniform u_a has this many elements).
    int param_count = 1;
    /// From a `-- bbox: ...` comment (HyperFun polygonizer -b syntax), if present.
    std::optional<Bbox> bbox;
    /// From a `-- params: p1,p2,...` comment (polygonizer -a syntax), if present.
    std::optional<std::vector<double>> params;
};

/// Limits of a bounding box, so that the GPU's single-precision floats can hold it: lengths
/// between 1e-15 and 1e15 (fields scale with their squares, which then stay within float range)
/// and every side at least 1e-6 of the largest coordinate (about 8 float steps; a thinner box
/// cannot be told apart from a plane).
inline constexpr double k_bbox_max_coordinate = 1e15;
inline constexpr double k_bbox_min_side = 1e-15;
inline constexpr double k_bbox_min_relative_side = 1e-6;

/// Parses the polygonizer's -b syntax: 1 number (cube [-v,v]^3), 2 (every axis [v1,v2]), 3
/// (half-extents per axis) or 6 (xmin,ymin,zmin,xmax,ymax,zmax), separated by commas or spaces.
/// Returns nullopt and sets `error` (a plain sentence) when the text is not one of those, the
/// box is empty or inverted, or it is beyond the limits above.
std::optional<Bbox> parse_bbox(const std::string& text, std::string& error);

/// Parses a comma-separated list of numbers (-a syntax).
std::optional<std::vector<double>> parse_number_list(const std::string& text, std::string& error);

} // namespace hf
