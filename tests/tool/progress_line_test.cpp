// The progress line's text, on a fake clock and a string stream: what a terminal gets, and that
// a pipe or --quiet gets nothing.

#include <sstream>

#include <gtest/gtest.h>

#include "host/tool/progress_line.hpp"

namespace hf::tool {
namespace {

/// A clock that the test moves by hand.
struct FakeClock {
    double now = 100.0;
    SecondsClock clock() {
        return [this] { return now; };
    }
};

ProgressSettings terminal(bool from_start) {
    ProgressSettings settings;
    settings.terminal = true;
    settings.from_start = from_start;
    return settings;
}

TEST(ProgressLine, TurntableShowsFramesTimeAndTimeLeftFromTheStart) {
    FakeClock time;
    std::ostringstream out;
    ProgressLine progress(out, "hfsketch render: ", 3, terminal(true), time.clock());
    progress.update();
    EXPECT_EQ(out.str(), "\r\x1b[Khfsketch render: 0/3 frames, 0.0 s");
    out.str("");
    time.now += 2.0;
    progress.frame_done();
    EXPECT_EQ(out.str(), "\r\x1b[Khfsketch render: 1/3 frames, 2.0 s, about 4.0 s left");
    out.str("");
    progress.update(); // nothing changed: nothing written
    EXPECT_EQ(out.str(), "");
    time.now += 1.0;
    progress.message("a warning");
    EXPECT_EQ(out.str(), "\r\x1b[Ka warning\n\r\x1b[Khfsketch render: 1/3 frames, 3.0 s, about "
                         "6.0 s left");
    out.str("");
    time.now += 3.0;
    progress.frame_done();
    progress.frame_done();
    progress.finish();
    EXPECT_EQ(out.str(), "\r\x1b[Khfsketch render: 2/3 frames, 6.0 s, about 3.0 s left"
                         "\r\x1b[Khfsketch render: 3/3 frames, 6.0 s"
                         "\r\x1b[Khfsketch render: 3/3 frames in 6.0 s\n");
}

TEST(ProgressLine, APictureShowsProgressOnlyAfterASecond) {
    FakeClock time;
    std::ostringstream out;
    ProgressLine progress(out, "p: ", 1, terminal(false), time.clock());
    progress.update();
    time.now += 0.9;
    progress.update();
    progress.message("hfsketch render: warning: software");
    EXPECT_EQ(out.str(), "hfsketch render: warning: software\n");
    out.str("");
    time.now += 0.2;
    progress.update();
    EXPECT_EQ(out.str(), "\r\x1b[Kp: rendering, 1.1 s");
    out.str("");
    time.now += 0.5;
    progress.frame_done();
    progress.finish();
    EXPECT_EQ(out.str(), "\r\x1b[Kp: rendering, 1.6 s\r\x1b[Kp: rendered in 1.6 s\n");
}

TEST(ProgressLine, AQuickPictureShowsNothing) {
    FakeClock time;
    std::ostringstream out;
    ProgressLine progress(out, "p: ", 1, terminal(false), time.clock());
    time.now += 0.5;
    progress.frame_done();
    progress.finish();
    EXPECT_EQ(out.str(), "");
}

TEST(ProgressLine, NothingWithoutATerminalOrWithQuiet) {
    ProgressSettings pipe;
    pipe.from_start = true;
    ProgressSettings quiet = terminal(true);
    quiet.quiet = true;
    for (const ProgressSettings& settings : {pipe, quiet}) {
        FakeClock time;
        std::ostringstream out;
        ProgressLine progress(out, "p: ", 2, settings, time.clock());
        time.now += 5;
        progress.frame_done();
        progress.message("--stats line");
        progress.frame_done();
        progress.finish();
        EXPECT_EQ(out.str(), "--stats line\n");
    }
}

TEST(ProgressLine, ClearLeavesAnEmptyLineForTheError) {
    FakeClock time;
    std::ostringstream out;
    ProgressLine progress(out, "p: ", 2, terminal(true), time.clock());
    progress.update();
    progress.clear();
    progress.finish();
    EXPECT_EQ(out.str(), "\r\x1b[Kp: 0/2 frames, 0.0 s\r\x1b[K");
}

TEST(DurationText, SecondsMinutesHours) {
    EXPECT_EQ(duration_text(0.04), "0.0 s");
    EXPECT_EQ(duration_text(12.34), "12.3 s");
    EXPECT_EQ(duration_text(59.94), "59.9 s");
    EXPECT_EQ(duration_text(59.96), "1 min 00 s");
    EXPECT_EQ(duration_text(125), "2 min 05 s");
    EXPECT_EQ(duration_text(3725), "1 h 02 min");
}

} // namespace
} // namespace hf::tool
