#pragma once
// Grey of one pixel in each style (docs/rendering.md, "Styles"); strokes are inked afterwards
// (strokes.hpp). Shader counterpart: glsl/render/styles.glsl.

#include <cstdint>

#include "host/cpu_reference/megapixels.hpp"
#include "host/cpu_reference/shading.hpp"

namespace hf::render {

inline constexpr std::uint8_t k_white = 255;
inline constexpr std::uint8_t k_black = 0;

/// 255 * grey rounded half up, clamped to 0..255 (grey 0 black .. 1 white).
std::uint8_t grey_byte(double grey);

/// E that dithers pixel: the block's E when its centre ray hit, else the pixel's own.
double dither_light(const RaySample& pixel, const MegaPixel& block);

/// Ordered dithering with D(n): black where D[row][col] > n^2 E.
std::uint8_t dither_grey(int n, int row, int col, double e);

/// Random dithering: black where D8[row][col] + R (2 hash01(i, j, seed) - 1) > 64 E.
std::uint8_t random_grey(int i, int j, double e, double variation, std::uint32_t seed);

/// Grey of pixel (i, j) with sample `pixel` in block `block` (ignored by shaded and
/// silhouette): background white, silhouette black (not in shaded), interior by style
/// (strokes: white).
std::uint8_t pixel_grey(const RenderSetup& setup, const RaySample& pixel, const MegaPixel& block,
                        int i, int j);

} // namespace hf::render
