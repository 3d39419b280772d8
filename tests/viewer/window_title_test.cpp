// The window title and the screenshot file names.

#include <gtest/gtest.h>

#include "host/viewer/screenshot.hpp"
#include "host/viewer/window_title.hpp"

namespace hf::viewer {
namespace {

TEST(WindowTitle, ShowsTheStyleItsSettingsAndTheFrameTime) {
    render::RenderOptions options;
    TitleStatus status;
    status.model = "sphere.hf";
    EXPECT_EQ(window_title(options, status),
              "hfsketch view: sphere.hf | strokes | view 0,0 | threshold 0.20 | variation 10 | "
              "seed 1 | stroke 8 px | direction form, hatch 45 | anchor surface | lines contour "
              "2 px, crease 60 | H: keys");
    options.style = render::Style::Dither4;
    options.azimuth = -20.000000000000004;
    options.elevation = 35.5;
    options.threshold = 0.26;
    options.variation = 12.5;
    options.seed = 7;
    options.stroke_length = 11;
    options.line_width = 3;
    options.crease_angle = 75;
    options.hatch_angle = 120;
    options.crosshatch = true;
    options.stroke_anchor = render::StrokeAnchor::Screen;
    status.frame_ms = 123.456;
    status.preview = true;
    status.error = true;
    EXPECT_EQ(window_title(options, status),
              "hfsketch view: sphere.hf | dither4 | view -20,35.5 | threshold 0.26 | variation "
              "12.5 | seed 7 | stroke 11 px | direction form, hatch 120 | anchor screen | "
              "crosshatch | lines contour 3 px, crease 75 | H: keys | 123.5 ms | preview | error");
}

TEST(WindowTitle, PaperSettingsLeaveOutWhatTheyIgnore) {
    render::RenderOptions options;
    options.stroke_direction = render::StrokeDirection::Paper;
    options.lines = render::Lines::Paper;
    TitleStatus status;
    status.model = "cube.hf";
    EXPECT_EQ(window_title(options, status),
              "hfsketch view: cube.hf | strokes | view 0,0 | threshold 0.20 | variation 10 | "
              "seed 1 | stroke 8 px | direction paper | anchor surface | lines paper | H: keys");
}

TEST(ScreenshotPath, ReplacesTheFirstPercentD) {
    EXPECT_EQ(screenshot_path("shot_%d.png", 12), "shot_12.png");
    EXPECT_EQ(screenshot_path("a/%d/%d.png", 3), "a/3/%d.png");
    EXPECT_EQ(screenshot_path("shot.png", 5), "shot.png");
}

} // namespace
} // namespace hf::viewer
