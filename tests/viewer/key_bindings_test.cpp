// The viewer's keys, one row per key: what each does to the options and what it asks for.

#include <map>

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "host/viewer/key_bindings.hpp"

namespace hf::viewer {
namespace {

using render::RenderOptions;
using render::Style;

struct KeyCase {
    const char* name;
    int key;
    int mods;
    KeyCommand command;
    /// Checks the options after the key (starting from the defaults).
    void (*check)(const RenderOptions& options);
};

void unchanged(const RenderOptions& options) {
    const RenderOptions defaults;
    EXPECT_EQ(options.style, defaults.style);
    EXPECT_EQ(options.threshold, defaults.threshold);
    EXPECT_EQ(options.variation, defaults.variation);
    EXPECT_EQ(options.seed, defaults.seed);
    EXPECT_EQ(options.stroke_length, defaults.stroke_length);
    EXPECT_EQ(options.lines, defaults.lines);
    EXPECT_EQ(options.line_width, defaults.line_width);
    EXPECT_EQ(options.crease_angle, defaults.crease_angle);
    EXPECT_EQ(options.crosshatch, defaults.crosshatch);
    EXPECT_EQ(options.stroke_direction, defaults.stroke_direction);
    EXPECT_EQ(options.hatch_angle, defaults.hatch_angle);
    EXPECT_EQ(options.stroke_anchor, defaults.stroke_anchor);
}

const KeyCase k_cases[] = {
    {"1_shaded", GLFW_KEY_1, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Shaded); }},
    {"2_silhouette", GLFW_KEY_2, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Silhouette); }},
    {"3_dither8", GLFW_KEY_3, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Dither8); }},
    {"4_dither4", GLFW_KEY_4, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Dither4); }},
    {"5_random", GLFW_KEY_5, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Random); }},
    {"6_strokes", GLFW_KEY_6, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Strokes); }},
    {"7_colour_pencil", GLFW_KEY_7, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::ColourPencil); }},
    {"8_watercolour", GLFW_KEY_8, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Watercolour); }},
    {"9_brush", GLFW_KEY_9, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.style, Style::Brush); }},
    {"T_raises_threshold", GLFW_KEY_T, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.threshold, 0.2 + k_threshold_step); }},
    {"shift_T_lowers_threshold", GLFW_KEY_T, GLFW_MOD_SHIFT, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.threshold, 0.2 - k_threshold_step); }},
    {"V_raises_variation", GLFW_KEY_V, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.variation, 10 + k_variation_step); }},
    {"shift_V_lowers_variation", GLFW_KEY_V, GLFW_MOD_SHIFT, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.variation, 10 - k_variation_step); }},
    {"D_lengthens_strokes", GLFW_KEY_D, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.stroke_length, 8 + k_stroke_length_step); }},
    {"shift_D_shortens_strokes", GLFW_KEY_D, GLFW_MOD_SHIFT, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.stroke_length, 8 - k_stroke_length_step); }},
    {"S_reseeds", GLFW_KEY_S, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.seed, 2u); }},
    {"P_toggles_perspective", GLFW_KEY_P, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.perspective_fov, k_default_fov); }},
    {"L_switches_to_paper_lines", GLFW_KEY_L, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.lines, render::Lines::Paper); }},
    {"W_widens_lines", GLFW_KEY_W, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.line_width, 2 + k_line_width_step); }},
    {"shift_W_narrows_lines", GLFW_KEY_W, GLFW_MOD_SHIFT, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.line_width, 2 - k_line_width_step); }},
    {"E_raises_crease_angle", GLFW_KEY_E, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.crease_angle, 60 + k_crease_angle_step); }},
    {"shift_E_lowers_crease_angle", GLFW_KEY_E, GLFW_MOD_SHIFT, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.crease_angle, 60 - k_crease_angle_step); }},
    {"X_crosshatches", GLFW_KEY_X, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_TRUE(o.crosshatch); }},
    {"O_switches_to_paper_strokes", GLFW_KEY_O, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.stroke_direction, render::StrokeDirection::Paper); }},
    {"A_turns_the_hatching", GLFW_KEY_A, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.hatch_angle, 45 + k_hatch_angle_step); }},
    {"shift_A_turns_it_back", GLFW_KEY_A, GLFW_MOD_SHIFT, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_DOUBLE_EQ(o.hatch_angle, 45 - k_hatch_angle_step); }},
    {"N_anchors_strokes_on_screen", GLFW_KEY_N, 0, KeyCommand::Redraw,
     [](const RenderOptions& o) { EXPECT_EQ(o.stroke_anchor, render::StrokeAnchor::Screen); }},
    {"H_toggles_the_help", GLFW_KEY_H, 0, KeyCommand::ToggleHelp, unchanged},
    {"C_screenshot", GLFW_KEY_C, 0, KeyCommand::Screenshot, unchanged},
    {"F12_screenshot", GLFW_KEY_F12, 0, KeyCommand::Screenshot, unchanged},
    {"Esc_quits", GLFW_KEY_ESCAPE, 0, KeyCommand::Quit, unchanged},
    {"Q_quits", GLFW_KEY_Q, 0, KeyCommand::Quit, unchanged},
    {"other_keys_do_nothing", GLFW_KEY_Z, 0, KeyCommand::None, unchanged},
};

class KeyBindings : public ::testing::TestWithParam<KeyCase> {};

TEST_P(KeyBindings, Key) {
    RenderOptions options;
    CameraControls camera(k_default_fov);
    EXPECT_EQ(handle_key(GetParam().key, false, GetParam().mods, options, camera),
              GetParam().command);
    GetParam().check(options);
}

INSTANTIATE_TEST_SUITE_P(Keys, KeyBindings, ::testing::ValuesIn(k_cases),
                         [](const ::testing::TestParamInfo<KeyCase>& param) {
                             return std::string(param.param.name);
                         });

TEST(KeyBindingsRepeat, AdjustmentsRepeatButOneShotKeysDoNot) {
    RenderOptions options;
    CameraControls camera(k_default_fov);
    EXPECT_EQ(handle_key(GLFW_KEY_T, true, 0, options, camera), KeyCommand::Redraw);
    EXPECT_EQ(handle_key(GLFW_KEY_Q, true, 0, options, camera), KeyCommand::None);
    EXPECT_EQ(handle_key(GLFW_KEY_C, true, 0, options, camera), KeyCommand::None);
    EXPECT_EQ(handle_key(GLFW_KEY_P, true, 0, options, camera), KeyCommand::None);
    EXPECT_EQ(handle_key(GLFW_KEY_H, true, 0, options, camera), KeyCommand::None);
    // A held switch would flicker between its two settings.
    EXPECT_EQ(handle_key(GLFW_KEY_L, true, 0, options, camera), KeyCommand::None);
    EXPECT_EQ(handle_key(GLFW_KEY_X, true, 0, options, camera), KeyCommand::None);
    EXPECT_EQ(handle_key(GLFW_KEY_W, true, 0, options, camera), KeyCommand::Redraw);
    EXPECT_FALSE(options.perspective_fov.has_value());
    EXPECT_EQ(options.lines, render::Lines::Contour);
    EXPECT_FALSE(options.crosshatch);
}

TEST(KeyBindingsSwitches, PressedTwiceTheyComeBack) {
    RenderOptions options;
    CameraControls camera(k_default_fov);
    for (const int key : {GLFW_KEY_L, GLFW_KEY_X, GLFW_KEY_O, GLFW_KEY_N}) {
        handle_key(key, false, 0, options, camera);
        handle_key(key, false, 0, options, camera);
    }
    const RenderOptions defaults;
    EXPECT_EQ(options.lines, defaults.lines);
    EXPECT_EQ(options.crosshatch, defaults.crosshatch);
    EXPECT_EQ(options.stroke_direction, defaults.stroke_direction);
    EXPECT_EQ(options.stroke_anchor, defaults.stroke_anchor);
}

// The list H shows is the table handle_key acts on: every listed key does something, and every
// key that does something is listed, once.
TEST(KeyHelpList, ListsExactlyTheKeysThatAct) {
    std::map<int, int> listed;
    for (const KeyHelp& row : key_help()) {
        EXPECT_FALSE(row.label.empty());
        EXPECT_FALSE(row.what.empty());
        EXPECT_FALSE(row.keys.empty()) << row.label;
        for (const int key : row.keys) {
            ++listed[key];
        }
    }
    for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key) {
        for (const int mods : {0, GLFW_MOD_SHIFT}) {
            RenderOptions options;
            CameraControls camera(k_default_fov);
            const bool acts = handle_key(key, false, mods, options, camera) != KeyCommand::None;
            EXPECT_EQ(acts, listed.count(key) == 1) << "GLFW key " << key << " mods " << mods;
        }
        EXPECT_LE(listed[key], 1) << "GLFW key " << key << " is listed twice";
    }
    EXPECT_EQ(listed.count(GLFW_KEY_H), 1u);
    EXPECT_EQ(listed.count(GLFW_KEY_F12), 1u);
}

TEST(KeyBindingsRange, ValuesStayInRange) {
    RenderOptions options;
    CameraControls camera(k_default_fov);
    for (int k = 0; k < 100; ++k) {
        handle_key(GLFW_KEY_T, true, 0, options, camera);
        handle_key(GLFW_KEY_V, true, GLFW_MOD_SHIFT, options, camera);
        handle_key(GLFW_KEY_D, true, 0, options, camera);
        handle_key(GLFW_KEY_W, true, 0, options, camera);
        handle_key(GLFW_KEY_E, true, 0, options, camera);
        handle_key(GLFW_KEY_A, true, 0, options, camera);
    }
    EXPECT_EQ(options.line_width, 16.0);
    EXPECT_EQ(options.crease_angle, 180.0);
    // 45 + 100 * 15 degrees, turned round into 0..360.
    EXPECT_DOUBLE_EQ(options.hatch_angle, 105.0);
    EXPECT_EQ(options.threshold, 1.0);
    EXPECT_EQ(options.variation, 0.0);
    EXPECT_EQ(options.stroke_length, k_max_stroke_length);
    for (int k = 0; k < 100; ++k) {
        handle_key(GLFW_KEY_T, true, GLFW_MOD_SHIFT, options, camera);
        handle_key(GLFW_KEY_D, true, GLFW_MOD_SHIFT, options, camera);
        handle_key(GLFW_KEY_W, true, GLFW_MOD_SHIFT, options, camera);
        handle_key(GLFW_KEY_E, true, GLFW_MOD_SHIFT, options, camera);
    }
    EXPECT_EQ(options.line_width, 1.0);
    EXPECT_EQ(options.crease_angle, 0.0);
    EXPECT_EQ(options.threshold, 0.0);
    EXPECT_EQ(options.stroke_length, k_min_stroke_length);
}

TEST(KeyBindingsReset, RResetsTheCamera) {
    RenderOptions options;
    options.azimuth = 45;
    options.zoom = 2;
    CameraControls camera(k_default_fov);
    EXPECT_EQ(handle_key(GLFW_KEY_R, false, 0, options, camera), KeyCommand::Redraw);
    EXPECT_EQ(options.azimuth, 0.0);
    EXPECT_EQ(options.zoom, 1.0);
}

} // namespace
} // namespace hf::viewer
