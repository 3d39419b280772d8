// The viewer's keys, one row per key: what each does to the options and what it asks for.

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
    {"C_screenshot", GLFW_KEY_C, 0, KeyCommand::Screenshot, unchanged},
    {"F12_screenshot", GLFW_KEY_F12, 0, KeyCommand::Screenshot, unchanged},
    {"Esc_quits", GLFW_KEY_ESCAPE, 0, KeyCommand::Quit, unchanged},
    {"Q_quits", GLFW_KEY_Q, 0, KeyCommand::Quit, unchanged},
    {"other_keys_do_nothing", GLFW_KEY_X, 0, KeyCommand::None, unchanged},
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
    EXPECT_FALSE(options.perspective_fov.has_value());
}

TEST(KeyBindingsRange, ValuesStayInRange) {
    RenderOptions options;
    CameraControls camera(k_default_fov);
    for (int k = 0; k < 100; ++k) {
        handle_key(GLFW_KEY_T, true, 0, options, camera);
        handle_key(GLFW_KEY_V, true, GLFW_MOD_SHIFT, options, camera);
        handle_key(GLFW_KEY_D, true, 0, options, camera);
    }
    EXPECT_EQ(options.threshold, 1.0);
    EXPECT_EQ(options.variation, 0.0);
    EXPECT_EQ(options.stroke_length, k_max_stroke_length);
    for (int k = 0; k < 100; ++k) {
        handle_key(GLFW_KEY_T, true, GLFW_MOD_SHIFT, options, camera);
        handle_key(GLFW_KEY_D, true, GLFW_MOD_SHIFT, options, camera);
    }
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
