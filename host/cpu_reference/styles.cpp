#include "host/cpu_reference/styles.hpp"

#include <algorithm>
#include <cmath>

#include "host/render/bayer.hpp"
#include "host/render/hash.hpp"

namespace hf::render {

std::uint8_t grey_byte(double grey) {
    return static_cast<std::uint8_t>(std::clamp(std::floor(255.0 * grey + 0.5), 0.0, 255.0));
}

double dither_light(const RaySample& pixel, const MegaPixel& block) {
    return block.has_centre ? block.e : pixel.e;
}

std::uint8_t dither_grey(int n, int row, int col, double e) {
    double intensity = static_cast<double>(n * n) * e;
    return static_cast<double>(bayer_value(n, row, col)) > intensity ? k_black : k_white;
}

std::uint8_t random_grey(int i, int j, double e, double variation, std::uint32_t seed) {
    double u = hash01(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), seed);
    double d = static_cast<double>(bayer_value(8, j % 8, i % 8));
    return d + variation * (2.0 * u - 1.0) > 64.0 * e ? k_black : k_white;
}

std::uint8_t pixel_grey(const RenderSetup& setup, const RaySample& pixel, const MegaPixel& block,
                        int i, int j) {
    const RenderOptions& options = setup.options_;
    if (!pixel.hit) {
        return k_white;
    }
    if (options.style == Style::Shaded) {
        return grey_byte(pixel.e);
    }
    if (pixel.silhouette) {
        return k_black;
    }
    switch (options.style) {
    case Style::Dither8:
        return dither_grey(8, j % 8, i % 8, dither_light(pixel, block));
    case Style::Dither4:
        return dither_grey(4, j % 4, i % 4, dither_light(pixel, block));
    case Style::Random:
        return random_grey(i, j, dither_light(pixel, block), options.variation, options.seed);
    case Style::Shaded:
    case Style::Silhouette:
    case Style::Strokes:
    case Style::ColourPencil:
    case Style::Watercolour:
    case Style::Brush:
        break;
    }
    return k_white;
}

} // namespace hf::render
