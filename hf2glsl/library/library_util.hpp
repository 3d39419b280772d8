#pragma once
// Helpers shared by the CPU implementations of the HyperFun library (hf2glsl/library/*.cpp):
// the parameter kinds the rows are built from and reading points out of array arguments.

#include <span>

#include <glm/vec3.hpp>

#include "hf2glsl/builtins.hpp"

namespace hf::library {

/// Arguments of one call, in HyperFun order.
using Args = std::span<const ArgValue>;

/// Any real expression.
inline constexpr ParamSpec k_real{};
/// A point array read by a primitive: exactly 3 elements.
inline constexpr ParamSpec k_point{ArgKind::Array, {.extra = 3}};
/// A centre, vertex or reference point: exactly 3 elements.
inline constexpr ParamSpec k_center{ArgKind::Array, {.extra = 3}};
/// The point array a space transformation rewrites: at least 3 elements (only 3 are used).
inline constexpr ParamSpec k_target{ArgKind::Array, {.extra = 3, .at_least = true}, true};
/// The array whose length is the element count N of an N-element primitive.
inline constexpr ParamSpec k_n_elements{ArgKind::Array, {.per_n = 1, .defines_n = true}};
/// Another per-element array of an N-element primitive: at least N elements.
inline constexpr ParamSpec k_n_at_least{ArgKind::Array, {.per_n = 1, .at_least = true}};

/// Elements 1..3 of an array argument (at least 3 elements).
inline glm::dvec3 point(const ArgValue& array) {
    return {array.data[0], array.data[1], array.data[2]};
}

/// Writes `p` into elements 1..3 of an array argument.
inline void store_point(const ArgValue& array, const glm::dvec3& p) {
    array.data[0] = p.x;
    array.data[1] = p.y;
    array.data[2] = p.z;
}

/// Arguments of one interval-form call (docs/interval.md).
using IntervalArgs = std::span<const IntervalArg>;

/// Three intervals: a point array's elements 1..3 over a box.
struct IntervalVec3 {
    Interval x;
    Interval y;
    Interval z;
};

/// Elements 1..3 of an interval array argument (at least 3 elements).
inline IntervalVec3 interval_point(const IntervalArg& array) {
    return {array.data[0], array.data[1], array.data[2]};
}

/// Writes `p` into elements 1..3 of an interval array argument.
inline void store_interval_point(const IntervalArg& array, const IntervalVec3& p) {
    array.data[0] = p.x;
    array.data[1] = p.y;
    array.data[2] = p.z;
}

/// Componentwise a - b.
inline IntervalVec3 sub(const IntervalVec3& a, const IntervalVec3& b) {
    return {iv::sub(a.x, b.x), iv::sub(a.y, b.y), iv::sub(a.z, b.z)};
}

/// Argument 0 minus argument 1 (a point array and a centre) over intervals.
inline IntervalVec3 relative_position(std::span<const IntervalArg> args) {
    return sub(interval_point(args[0]), interval_point(args[1]));
}

/// dot(d, d) as a sum of squares (each square is tight).
inline Interval sum_of_squares(const IntervalVec3& d) {
    return iv::add(iv::add(iv::square(d.x), iv::square(d.y)), iv::square(d.z));
}

} // namespace hf::library
