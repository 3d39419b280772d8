// The CPU reference against closed-form answers for models/sphere.hf (radius 5 at the origin,
// bbox [-5.5, 5.5]^3), not against itself: the silhouette ring width from |n_z| < T, the
// dither pattern and the stroke counts and directions from the exact normal and light.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {
namespace {

constexpr int k_size = 300;
constexpr double k_radius = 5.0;
constexpr double k_half_box = 5.5;
constexpr double k_pixel = 2 * k_half_box / k_size;
constexpr int k_block = 8;

// The standard D(8) (docs/paper-notes.md), written out here rather than read from the renderer.
constexpr std::array<std::array<int, 8>, 8> k_d8{{
    {0, 32, 8, 40, 2, 34, 10, 42},
    {48, 16, 56, 24, 50, 18, 58, 26},
    {12, 44, 4, 36, 14, 46, 6, 38},
    {60, 28, 52, 20, 62, 30, 54, 22},
    {3, 35, 11, 43, 1, 33, 9, 41},
    {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37},
    {63, 31, 55, 23, 61, 29, 53, 21},
}};

const CompileResult& sphere() {
    static const CompileResult model = compile_model("sphere.hf");
    return model;
}

/// Image point (px, py) in model x, y at view 0,0.
glm::dvec2 model_xy(double px, double py) {
    return glm::dvec2(-k_half_box + px * k_pixel, k_half_box - py * k_pixel);
}

/// Where the ray of image point (px, py) meets the sphere, if it does.
std::optional<glm::dvec3> sphere_hit(double px, double py) {
    glm::dvec2 xy = model_xy(px, py);
    double z2 = k_radius * k_radius - glm::dot(xy, xy);
    if (z2 < 0) {
        return std::nullopt;
    }
    return glm::dvec3(xy, std::sqrt(z2));
}

double lambert(const glm::dvec3& n, const glm::dvec3& p, const glm::dvec3& light) {
    return std::max(0.0, glm::dot(n, glm::normalize(light - p)));
}

/// The exact E at a sphere point (lights at world positions: the bbox is centred at 0).
double exact_light(const glm::dvec3& p, bool with_sub) {
    glm::dvec3 n = p / k_radius;
    double e_main = lambert(n, p, glm::dvec3(60, 60, 100));
    if (!with_sub) {
        return e_main;
    }
    return e_main + (1 - e_main) * 0.5 * lambert(n, p, glm::dvec3(60, -60, 50));
}

/// The possible dither counts for intensity I >= 0: one, or two when I is within `margin` of a
/// positive integer (where the renderer's E may round either way; E is clamped at 0).
std::pair<int, int> count_range(double intensity, double margin) {
    auto count = [](double i) {
        int black = 0;
        for (const auto& row : k_d8) {
            for (int d : row) {
                black += d > i ? 1 : 0;
            }
        }
        return black;
    };
    return {count(intensity + margin), count(std::max(0.0, intensity - margin))};
}

int table_one(int black) { return black <= 9 ? 0 : black <= 32 ? 1 : black <= 48 ? 2 : 3; }

/// Length of the black run starting at the first non-white pixel of the line through
/// `pixels` (the image row or column as a function of the index).
template <typename Pixel> int rim_run(Pixel pixel) {
    int start = 0;
    while (start < k_size && pixel(start) == 255) {
        ++start;
    }
    int end = start;
    while (end < k_size && pixel(end) == 0) {
        ++end;
    }
    return end - start;
}

class SilhouetteRing : public ::testing::TestWithParam<double> {};

TEST_P(SilhouetteRing, WidthFollowsTheNormalThreshold) {
    const double threshold = GetParam();
    RenderOptions options = options_for(sphere(), Style::Silhouette, k_size);
    options.threshold = threshold;
    const RenderResult result = render_cpu(sphere(), options, 2);
    // Silhouette where n_z = sqrt(1 - (r/R)^2) < T, i.e. r > R sqrt(1 - T^2).
    const double expected = (k_radius - k_radius * std::sqrt(1 - threshold * threshold)) / k_pixel;
    const GreyImage& image = result.image;
    for (int line : {k_size / 2 - 1, k_size / 2}) {
        const int left = rim_run([&](int k) { return image.at(k, line); });
        const int right = rim_run([&](int k) { return image.at(k_size - 1 - k, line); });
        const int top = rim_run([&](int k) { return image.at(line, k); });
        const int bottom = rim_run([&](int k) { return image.at(line, k_size - 1 - k); });
        for (int run : {left, right, top, bottom}) {
            EXPECT_NEAR(run, expected, 1.0) << "T " << threshold << ", line " << line;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Thresholds, SilhouetteRing, ::testing::Values(0.2, 0.4));

TEST(SphereAnalytic, Dither8PatternFromTheExactLight) {
    RenderOptions options = options_for(sphere(), Style::Dither8, k_size);
    options.sub_light = std::nullopt;
    const RenderResult result = render_cpu(sphere(), options, 2);
    // Blocks whose every pixel centre is at least 1.5 pixels inside the silhouette ring.
    const double inner =
        k_radius * std::sqrt(1 - options.threshold * options.threshold) - 1.5 * k_pixel;
    int blocks = 0;
    int ambiguous = 0;
    for (int by = 0; by < k_size / k_block; ++by) {
        for (int bx = 0; bx < k_size / k_block; ++bx) {
            bool inside = true;
            for (int cy : {0, k_block}) {
                for (int cx : {0, k_block}) {
                    glm::dvec2 corner = model_xy(k_block * bx + cx, k_block * by + cy);
                    inside = inside && glm::length(corner) < inner;
                }
            }
            if (!inside) {
                continue;
            }
            ++blocks;
            const double e = exact_light(*sphere_hit(k_block * bx + 4, k_block * by + 4), false);
            const std::pair<int, int> range = count_range(64 * e, 1e-3);
            ambiguous += range.first != range.second ? 1 : 0;
            int black = 0;
            for (int row = 0; row < k_block; ++row) {
                for (int col = 0; col < k_block; ++col) {
                    std::uint8_t grey = result.image.at(k_block * bx + col, k_block * by + row);
                    ASSERT_TRUE(grey == 0 || grey == 255);
                    black += grey == 0 ? 1 : 0;
                    if (range.first == range.second) {
                        EXPECT_EQ(grey == 0, k_d8[row][col] > 64 * e)
                            << "block " << bx << "," << by << " pixel " << col << "," << row;
                    }
                }
            }
            EXPECT_GE(black, range.first) << "block " << bx << "," << by << ", E " << e;
            EXPECT_LE(black, range.second) << "block " << bx << "," << by << ", E " << e;
        }
    }
    // The disk of radius ~4.9 / 0.0367 = 133 pixels holds about 800 such blocks.
    EXPECT_GT(blocks, 700);
    EXPECT_LT(ambiguous, 10);
}

TEST(SphereAnalytic, StrokeCountsAndDirectionsFromTheExactNormal) {
    RenderOptions options = options_for(sphere(), Style::Strokes, k_size);
    const RenderResult result = render_cpu(sphere(), options, 2);
    // Group the strokes by the stroke centre C of their block (the centre of pixel
    // (8 bx + 4, 8 by + 4)): stroke 0 is centred on it, strokes 1 and 2 within 3.7 pixels, less
    // than half the block pitch.
    std::map<std::pair<int, int>, std::vector<StrokeSegment>> by_block;
    for (const StrokeSegment& stroke : result.strokes) {
        glm::dvec2 mid = (stroke.from + stroke.to) * 0.5;
        int bx = static_cast<int>(std::floor((mid.x - 0.5) / k_block));
        int by = static_cast<int>(std::floor((mid.y - 0.5) / k_block));
        glm::dvec2 centre(k_block * bx + 4.5, k_block * by + 4.5);
        ASSERT_LT(glm::length(mid - centre), 3.7);
        by_block[{bx, by}].push_back(stroke);
    }
    const int blocks_across = (k_size + k_block - 1) / k_block;
    int checked = 0;
    int with_strokes = 0;
    for (int by = 0; by < blocks_across; ++by) {
        for (int bx = 0; bx < blocks_across; ++bx) {
            const double px = k_block * bx + 4;
            const double py = k_block * by + 4;
            const double r = glm::length(model_xy(px, py));
            const auto found = by_block.find({bx, by});
            const std::size_t count = found == by_block.end() ? 0 : found->second.size();
            if (r > k_radius + 0.1 * k_pixel) {
                EXPECT_EQ(count, 0u) << "block " << bx << "," << by << " misses the sphere";
                continue;
            }
            if (r > k_radius - 0.1 * k_pixel) {
                continue; // the centre ray grazes the rim
            }
            const glm::dvec3 p = *sphere_hit(px, py);
            const double e = exact_light(p, true);
            const std::pair<int, int> range = count_range(64 * e, 1e-3);
            EXPECT_GE(static_cast<int>(count), table_one(range.first))
                << "block " << bx << "," << by << ", E " << e;
            EXPECT_LE(static_cast<int>(count), table_one(range.second))
                << "block " << bx << "," << by << ", E " << e;
            ++checked;
            if (count == 0) {
                continue;
            }
            ++with_strokes;
            // Perpendicular to the normal's screen projection (nx, -ny), y down.
            const glm::dvec2 normal = glm::normalize(glm::dvec2(p.x, -p.y));
            for (const StrokeSegment& stroke : found->second) {
                const glm::dvec2 direction = glm::normalize(stroke.to - stroke.from);
                EXPECT_LT(std::abs(glm::dot(direction, normal)), 1e-3)
                    << "block " << bx << "," << by;
                EXPECT_NEAR(glm::length(stroke.to - stroke.from), options.stroke_length, 1e-9);
                EXPECT_NEAR(stroke.grey, 0.75 * e, 1e-3);
            }
        }
    }
    EXPECT_GT(checked, 800);
    EXPECT_GT(with_strokes, 600);
}

} // namespace
} // namespace hf::render::test
