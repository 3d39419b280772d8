// D(4) and D(8) against the standard Bayer matrices (docs/paper-notes.md gives rows 0 and 7
// of D(8)).
#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "host/render/bayer.hpp"

namespace hf::render {
namespace {

constexpr std::array<std::array<int, 8>, 8> k_expected_d8{{
    {0, 32, 8, 40, 2, 34, 10, 42},
    {48, 16, 56, 24, 50, 18, 58, 26},
    {12, 44, 4, 36, 14, 46, 6, 38},
    {60, 28, 52, 20, 62, 30, 54, 22},
    {3, 35, 11, 43, 1, 33, 9, 41},
    {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37},
    {63, 31, 55, 23, 61, 29, 53, 21},
}};

constexpr std::array<std::array<int, 4>, 4> k_expected_d4{{
    {0, 8, 2, 10},
    {12, 4, 14, 6},
    {3, 11, 1, 9},
    {15, 7, 13, 5},
}};

TEST(Bayer, D8MatchesTheStandardMatrix) {
    for (int row = 0; row < 8; ++row) {
        for (int col = 0; col < 8; ++col) {
            EXPECT_EQ(bayer_value(8, row, col), k_expected_d8[row][col]) << row << "," << col;
        }
    }
}

TEST(Bayer, D4MatchesTheStandardMatrix) {
    for (int row = 0; row < 4; ++row) {
        for (int col = 0; col < 4; ++col) {
            EXPECT_EQ(bayer_value(4, row, col), k_expected_d4[row][col]) << row << "," << col;
        }
    }
}

TEST(Bayer, EveryLevelOnce) {
    std::array<int, 64> d8 = k_bayer8;
    std::sort(d8.begin(), d8.end());
    std::array<int, 16> d4 = k_bayer4;
    std::sort(d4.begin(), d4.end());
    for (int k = 0; k < 64; ++k) {
        EXPECT_EQ(d8[static_cast<std::size_t>(k)], k);
    }
    for (int k = 0; k < 16; ++k) {
        EXPECT_EQ(d4[static_cast<std::size_t>(k)], k);
    }
}

} // namespace
} // namespace hf::render
