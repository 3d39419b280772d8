// --frames FIRST-LAST against --turntable N: one line per case, the whole message when it fails.

#include <gtest/gtest.h>

#include "host/tool/frame_range.hpp"

namespace hf::tool {
namespace {

struct RangeCase {
    const char* text;
    int total;
    int first;
    int last;
};

TEST(FrameRange, GoodRanges) {
    const RangeCase cases[] = {
        {"", 0, 0, 0},    {"", 6, 0, 5},          {"2-4", 6, 2, 4},           {"0-5", 6, 0, 5},
        {"3-3", 6, 3, 3}, {"007-009", 360, 7, 9}, {"350-359", 360, 350, 359},
    };
    for (const RangeCase& c : cases) {
        std::string error;
        const std::optional<FrameRange> range = parse_frame_range(c.text, c.total, error);
        ASSERT_TRUE(range) << c.text << ": " << error;
        EXPECT_EQ(range->first, c.first) << c.text;
        EXPECT_EQ(range->last, c.last) << c.text;
        EXPECT_EQ(range->total, std::max(c.total, 1)) << c.text;
        EXPECT_EQ(range->count(), c.last - c.first + 1) << c.text;
    }
}

struct BadCase {
    const char* text;
    int total;
    const char* error;
};

constexpr const char* k_expected_form =
    "expected FIRST-LAST, frame numbers counted from 0 as in the file names (e.g. 0-9)";

TEST(FrameRange, BadRangesSayWhy) {
    const std::string form = k_expected_form;
    const BadCase cases[] = {
        {"2-4", 0, "--frames needs --turntable N (it picks frames of a turntable)"},
        {"4-2", 6, "bad --frames '4-2': the first frame comes after the last"},
        {"2-6", 6, "bad --frames '2-6': --turntable 6 has frames 0 to 5"},
        {"6-6", 6, "bad --frames '6-6': --turntable 6 has frames 0 to 5"},
        {"1-99999999999", 6, nullptr},
        {"abc", 6, nullptr},
        {"3", 6, nullptr},
        {"-3", 6, nullptr},
        {"1-", 6, nullptr},
        {"1-2-3", 6, nullptr},
        {"+1-2", 6, nullptr},
        {" 1-2", 6, nullptr},
        {"1.5-2", 6, nullptr},
    };
    for (const BadCase& c : cases) {
        std::string error;
        EXPECT_FALSE(parse_frame_range(c.text, c.total, error)) << c.text;
        const std::string expected =
            c.error ? std::string(c.error) : "bad --frames '" + std::string(c.text) + "': " + form;
        EXPECT_EQ(error, expected) << c.text;
    }
}

} // namespace
} // namespace hf::tool
