#pragma once
// Bayer ordered-dither matrices D(4) and D(8) (docs/paper-notes.md 3.1), built by the paper's
// recursion D(n) = [[4 D(n/2) + D2[0][0] U, 4 D(n/2) + D2[0][1] U], [4 D(n/2) + D2[1][0] U,
// 4 D(n/2) + D2[1][1] U]] with D2 = [[0, 2], [3, 1]]. Stored row-major: index row * n + col.
// GLSL twin: glsl/render/bayer.glsl (the same tables written out as const int arrays, and
// bayer_value with the same arguments).

#include <array>
#include <cstddef>

namespace hf::render {

/// Entries of D(n): n * n.
template <int N>
inline constexpr std::size_t k_bayer_entries = static_cast<std::size_t>(N) *
                                               static_cast<std::size_t>(N);

/// D(n) as a flat row-major table of n * n entries (n a power of two, at least 2).
template <int N> constexpr std::array<int, k_bayer_entries<N>> bayer_matrix() {
    std::array<int, k_bayer_entries<N>> d{};
    if constexpr (N == 2) {
        d = {0, 2, 3, 1};
    } else {
        constexpr int half = N / 2;
        // Plain locals: clang 14 cannot use bayer_matrix<2> in a constexpr variable while it is
        // instantiating bayer_matrix<N>; the static_asserts below still check the result.
        const auto inner = bayer_matrix<half>();
        const auto d2 = bayer_matrix<2>();
        for (int row = 0; row < N; ++row) {
            for (int col = 0; col < N; ++col) {
                int quadrant = (row / half) * 2 + (col / half);
                d[static_cast<std::size_t>(row * N + col)] =
                    4 * inner[static_cast<std::size_t>((row % half) * half + (col % half))] +
                    d2[static_cast<std::size_t>(quadrant)];
            }
        }
    }
    return d;
}

/// D(4), 16 levels (style dither4).
inline constexpr std::array<int, 16> k_bayer4 = bayer_matrix<4>();
/// D(8), 64 levels (styles dither8, random and the stroke counts).
inline constexpr std::array<int, 64> k_bayer8 = bayer_matrix<8>();

static_assert(k_bayer8[0] == 0 && k_bayer8[1] == 32 && k_bayer8[2] == 8 && k_bayer8[3] == 40 &&
                  k_bayer8[4] == 2 && k_bayer8[5] == 34 && k_bayer8[6] == 10 && k_bayer8[7] == 42,
              "D(8) row 0 must be 0 32 8 40 2 34 10 42 (docs/paper-notes.md)");
static_assert(k_bayer8[56] == 63 && k_bayer8[57] == 31 && k_bayer8[58] == 55 &&
                  k_bayer8[59] == 23 && k_bayer8[60] == 61 && k_bayer8[61] == 29 &&
                  k_bayer8[62] == 53 && k_bayer8[63] == 21,
              "D(8) row 7 must be 63 31 55 23 61 29 53 21 (docs/paper-notes.md)");

/// D(n)[row][col] for n = 4 or 8 (any other n reads D(8)); row and col in [0, n).
constexpr int bayer_value(int n, int row, int col) {
    if (n == 4) {
        return k_bayer4[static_cast<std::size_t>(row * 4 + col)];
    }
    return k_bayer8[static_cast<std::size_t>(row * 8 + col)];
}

} // namespace hf::render
