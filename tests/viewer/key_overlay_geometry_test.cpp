// The H overlay's triangles, without a GL: the panel holds a row of letters for every key.

#include <gtest/gtest.h>

#include "host/viewer/key_overlay_geometry.hpp"

namespace hf::viewer {
namespace {

/// Whether some letter triangle lies within rows [top, bottom) of the panel, between columns
/// [left, right).
bool letters_within(const OverlayGeometry& geometry, float left, float right, float top,
                    float bottom) {
    for (const OverlayVertex& v : geometry.triangles) {
        if (v.grey == k_overlay_text_grey && v.x >= left && v.x < right && v.y >= top &&
            v.y < bottom) {
            return true;
        }
    }
    return false;
}

TEST(KeyOverlayGeometry, EveryKeyHasARowOfLettersInThePanel) {
    const std::vector<KeyHelp> rows = key_help();
    const OverlayGeometry geometry = key_overlay_geometry(rows);
    ASSERT_EQ(geometry.triangles.size() % 3, 0u);
    EXPECT_FLOAT_EQ(geometry.height,
                    2 * k_overlay_margin + k_overlay_row_height * static_cast<float>(rows.size()));
    // The panel first, covering the whole overlay.
    ASSERT_GE(geometry.triangles.size(), 6u);
    EXPECT_EQ(geometry.triangles[0].grey, k_overlay_panel_grey);
    for (const OverlayVertex& v : geometry.triangles) {
        EXPECT_GE(v.x, 0);
        EXPECT_LE(v.x, geometry.width);
        EXPECT_GE(v.y, 0);
        EXPECT_LE(v.y, geometry.height);
    }
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const float top = k_overlay_margin + k_overlay_row_height * static_cast<float>(k);
        // The keys column and the description column both have letters in row k.
        EXPECT_TRUE(letters_within(geometry, 0, 40, top, top + k_overlay_row_height))
            << rows[k].label;
        EXPECT_TRUE(letters_within(geometry, 80, geometry.width, top, top + k_overlay_row_height))
            << rows[k].what;
    }
    EXPECT_FALSE(letters_within(geometry, 0, geometry.width, geometry.height - k_overlay_margin,
                                geometry.height));
}

TEST(KeyOverlayGeometry, ALongerListMakesATallerWiderPanel) {
    std::vector<KeyHelp> rows = {{{0}, "Q", "quit"}};
    const OverlayGeometry one = key_overlay_geometry(rows);
    rows.push_back({{1}, "C or F12", "screenshot of what is shown"});
    const OverlayGeometry two = key_overlay_geometry(rows);
    EXPECT_FLOAT_EQ(two.height - one.height, k_overlay_row_height);
    EXPECT_GT(two.width, one.width);
    EXPECT_GT(two.triangles.size(), one.triangles.size());
}

} // namespace
} // namespace hf::viewer
