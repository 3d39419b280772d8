// The H overlay drawn offscreen (EGL surfaceless): a dark panel in the top-left corner with a
// row of white letters for every key, nothing drawn elsewhere.

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "host/context/egl_context.hpp"
#include "host/gl/float_target.hpp"
#include "host/viewer/key_overlay.hpp"
#include "host/viewer/key_overlay_geometry.hpp"

namespace hf::viewer {
namespace {

/// The grey the target holds where the overlay draws nothing.
constexpr float k_background = 0.5f;

/// Whether `value` is `grey` as the shader writes it (a byte over 255).
bool is_grey(float value, float grey) { return std::abs(value - grey) < 0.5f / 255.0f; }

struct Drawn {
    int width;
    int height;
    int scale;
    /// Row 0 at the top.
    std::vector<float> pixels;

    float at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
};

Drawn draw_overlay(int width, int height) {
    std::string error;
    const std::unique_ptr<host::GlContext> context = host::create_egl_surfaceless_context(error);
    if (!context) {
        ADD_FAILURE() << error;
        return {};
    }
    const host::GlFunctions& gl = context->gl();
    std::optional<KeyOverlay> overlay = KeyOverlay::create(gl, error);
    std::optional<host::FloatTarget> target =
        host::FloatTarget::create(gl, width, height, 1, error);
    if (!overlay || !target) {
        ADD_FAILURE() << error;
        return {};
    }
    const float clear[4] = {k_background, k_background, k_background, 1};
    gl.glClearNamedFramebufferfv(target->framebuffer(), GL_COLOR, 0, clear);
    target->bind();
    overlay->draw(width, height);
    std::optional<std::vector<float>> texels = target->read_back(error);
    if (!texels) {
        ADD_FAILURE() << error;
        return {};
    }
    Drawn drawn{width, height, overlay->scale_for(width, height), {}};
    for (int y = height - 1; y >= 0; --y) {
        const auto row = texels->begin() + static_cast<std::ptrdiff_t>(y) * width;
        drawn.pixels.insert(drawn.pixels.end(), row, row + width);
    }
    return drawn;
}

void expect_the_list(int width, int height, int expected_scale) {
    const Drawn drawn = draw_overlay(width, height);
    ASSERT_FALSE(drawn.pixels.empty());
    EXPECT_EQ(drawn.scale, expected_scale);
    const std::vector<KeyHelp> rows = key_help();
    const OverlayGeometry geometry = key_overlay_geometry(rows);
    const int right = k_overlay_inset + static_cast<int>(geometry.width) * drawn.scale;
    const int bottom = k_overlay_inset + static_cast<int>(geometry.height) * drawn.scale;
    ASSERT_LE(right, width);
    ASSERT_LE(bottom, height);
    int outside_changed = 0;
    int inside_other = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float v = drawn.at(x, y);
            const bool inside =
                x >= k_overlay_inset && x < right && y >= k_overlay_inset && y < bottom;
            if (!inside && v != k_background) {
                ++outside_changed;
            }
            if (inside && !is_grey(v, k_overlay_panel_grey) && !is_grey(v, k_overlay_text_grey)) {
                ++inside_other;
            }
        }
    }
    EXPECT_EQ(outside_changed, 0);
    EXPECT_EQ(inside_other, 0);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const int top =
            k_overlay_inset +
            static_cast<int>(k_overlay_margin + k_overlay_row_height * static_cast<float>(k)) *
                drawn.scale;
        int letters = 0;
        for (int y = top; y < top + static_cast<int>(k_overlay_row_height) * drawn.scale; ++y) {
            for (int x = k_overlay_inset; x < right; ++x) {
                letters += is_grey(drawn.at(x, y), k_overlay_text_grey) ? 1 : 0;
            }
        }
        EXPECT_GT(letters, 20) << "row " << k << ": " << rows[k].label << " " << rows[k].what;
    }
}

TEST(KeyOverlay, ListsEveryKeyAtTwiceTheSizeWhereItFits) { expect_the_list(1000, 700, 2); }

TEST(KeyOverlay, ListsEveryKeyAtTheFontsSizeInASmallWindow) { expect_the_list(500, 300, 1); }

} // namespace
} // namespace hf::viewer
