// Bayer ordered-dither matrices D(4) and D(8) (docs/paper-notes.md 3.1), row-major:
// index row * n + col.
// C++ twin: host/render/bayer.hpp, which builds the same tables by the paper's recursion.

// D(4), 16 levels (style dither4).
const int k_bayer4[16] = int[16](
     0,  8,  2, 10,
    12,  4, 14,  6,
     3, 11,  1,  9,
    15,  7, 13,  5);

// D(8), 64 levels (styles dither8, random and the stroke counts).
const int k_bayer8[64] = int[64](
     0, 32,  8, 40,  2, 34, 10, 42,
    48, 16, 56, 24, 50, 18, 58, 26,
    12, 44,  4, 36, 14, 46,  6, 38,
    60, 28, 52, 20, 62, 30, 54, 22,
     3, 35, 11, 43,  1, 33,  9, 41,
    51, 19, 59, 27, 49, 17, 57, 25,
    15, 47,  7, 39, 13, 45,  5, 37,
    63, 31, 55, 23, 61, 29, 53, 21);

// D(n)[row][col] for n = 4 or 8 (any other n reads D(8)); row and col in [0, n).
int bayer_value(int n, int row, int col) {
    if (n == 4) {
        return k_bayer4[row * 4 + col];
    }
    return k_bayer8[row * 8 + col];
}
