// The PCG hash of docs/rendering.md. The expected values were computed from the formula in the
// docs with an independent big-integer implementation (Python, masking to 32 bits).
#include <gtest/gtest.h>

#include "host/render/hash.hpp"

namespace hf::render {
namespace {

TEST(Hash, PcgKnownValues) {
    EXPECT_EQ(pcg(0u), 129708002u);
    EXPECT_EQ(pcg(1u), 2831084092u);
    EXPECT_EQ(pcg(0xffffffffu), 3861530882u);
}

TEST(Hash, HashKnownValues) {
    EXPECT_EQ(hash(0u, 0u, 0u), 2145236065u);
    EXPECT_EQ(hash(1u, 2u, 3u), 3847790828u);
    EXPECT_EQ(hash(7u, 9u, 1u), 4200232219u);
}

TEST(Hash, Hash01IsExactAndInRange) {
    EXPECT_EQ(hash01(1u, 2u, 3u), 0.8958835601806641f);
    EXPECT_EQ(hash01(7u, 9u, 1u), 0.9779427647590637f);
    for (std::uint32_t a = 0; a < 64; ++a) {
        for (std::uint32_t b = 0; b < 64; ++b) {
            float u = hash01(a, b, 5u);
            EXPECT_GE(u, 0.0f);
            EXPECT_LT(u, 1.0f);
            // float(hash >> 8) / 2^24 loses nothing: the same number in double.
            EXPECT_EQ(static_cast<double>(u),
                      static_cast<double>(hash(a, b, 5u) >> 8u) / 16777216.0);
        }
    }
}

TEST(Hash, DependsOnEveryArgument) {
    EXPECT_NE(hash(1u, 2u, 3u), hash(2u, 1u, 3u));
    EXPECT_NE(hash(1u, 2u, 3u), hash(1u, 2u, 4u));
    EXPECT_NE(hash(1u, 2u, 3u), hash(1u, 3u, 3u));
    static_assert(hash(4u, 5u, 6u) == hash(4u, 5u, 6u), "constexpr and deterministic");
}

} // namespace
} // namespace hf::render
