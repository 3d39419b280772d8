#pragma once
// The renderer's hash (docs/rendering.md, "Hash"): PCG's output permutation on uint32.
// GLSL twin: glsl/render/hash.glsl (same names, same order, uint arithmetic wraps in both).

#include <cstdint>

namespace hf::render {

/// PCG output permutation of `v` (wrapping uint32 arithmetic).
constexpr std::uint32_t pcg(std::uint32_t v) {
    std::uint32_t state = v * 747796405u + 2891336453u;
    std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

/// hash(a, b, seed) = pcg(a + pcg(b + pcg(seed))).
constexpr std::uint32_t hash(std::uint32_t a, std::uint32_t b, std::uint32_t seed) {
    return pcg(a + pcg(b + pcg(seed)));
}

/// hash mapped to [0, 1): float(hash >> 8) / 2^24, exact in float so both back ends agree.
constexpr float hash01(std::uint32_t a, std::uint32_t b, std::uint32_t seed) {
    return static_cast<float>(hash(a, b, seed) >> 8u) / 16777216.0f;
}

} // namespace hf::render
