#pragma once
// Random boxes in and around a model's bounding box, and sample points in them, for the interval
// containment tests (CPU: containment_test.cpp, GPU: tests/gpu/gpu_interval_test.cpp). The same
// on every machine: a seeded integer hash, no standard distributions.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "hf2glsl/model_info.hpp"

namespace hf::test {

/// An axis-aligned box, lo <= hi componentwise.
struct Box {
    glm::dvec3 lo;
    glm::dvec3 hi;
};

/// A deterministic stream of numbers in [0, 1) (splitmix64 of seed and a counter).
class HashStream {
  public:
    explicit HashStream(std::uint64_t seed) : state_(seed) {}
    double next();

  private:
    std::uint64_t state_;
};

/// `count` boxes: sizes cycle through 0 (a point), 1/512, 1/64, 1/16, 1/4 and 1 times the
/// model box's extent (each axis scaled again by a factor in [1/4, 1]); centres uniform in the
/// model box grown by a fifth of its extent on every side.
std::vector<Box> random_boxes(const Bbox& model_box, int count, std::uint64_t seed);

/// Points of `box`: its 8 corners, its centre and `interior` uniform points.
std::vector<glm::dvec3> box_samples(const Box& box, int interior, HashStream& hash);

} // namespace hf::test
