// The one timing helper counts milliseconds, with fractions, from its start point.

#include <chrono>

#include <gtest/gtest.h>

#include "host/render/stopwatch.hpp"

namespace hf::render {
namespace {

TEST(Stopwatch, CountsMillisecondsFromTheStartPoint) {
    const Clock::time_point start = Clock::now() - std::chrono::microseconds(2500);
    EXPECT_GE(milliseconds_since(start), 2.5);
    EXPECT_GE(milliseconds_since(Clock::now()), 0.0);
}

} // namespace
} // namespace hf::render
