#pragma once
// Helpers of the colour render tests: a red model, per-channel differences of RGB pictures and
// hues.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace hf::render::test {

/// A sphere that hfA_SetColor makes red (0.9, 0.05, 0.1), bbox 1.2.
inline constexpr const char* k_red_ball_source =
    "-- bbox: 1.2\nred_ball(x[3], a[1], s[3])\n{\n  array c[3];\n  c = [0, 0, 0];\n"
    "  ball = hfSphere(x, c, 1);\n  dummy = hfA_SetColor(ball, s, 0.9, 0.05, 0.1);\n"
    "  red_ball = ball;\n}\n";

/// Pixels whose R, G or B differ by more than `channel` (both pictures 3 bytes a pixel).
inline long long colour_differences(const std::vector<std::uint8_t>& a,
                                    const std::vector<std::uint8_t>& b, int channel) {
    long long count = 0;
    for (std::size_t k = 0; k + 2 < a.size() && k + 2 < b.size(); k += 3) {
        bool differs = false;
        for (std::size_t c = 0; c < 3; ++c) {
            differs = differs || std::abs(int(a[k + c]) - int(b[k + c])) > channel;
        }
        count += differs ? 1 : 0;
    }
    return count;
}

/// The hue (degrees, -180..180, 0 for red) of an RGB byte triple.
inline double hue_of(const std::uint8_t* rgb) {
    const double r = rgb[0] / 255.0;
    const double g = rgb[1] / 255.0;
    const double b = rgb[2] / 255.0;
    return std::atan2(std::sqrt(3.0) * (g - b), 2.0 * r - g - b) * 180.0 / M_PI;
}

} // namespace hf::render::test
