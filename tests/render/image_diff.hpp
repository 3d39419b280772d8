#pragma once
// Comparing two grey images with a declared tolerance, for the render tests: the number and
// fraction of pixels that differ by more than a channel tolerance and the largest difference.
// On failure the actual, expected and diff PNGs are written for a person to look at.

#include <string>

#include <gtest/gtest.h>

#include "host/render/image.hpp"

namespace hf::render::test {

/// How two images differ.
struct ImageDiff {
    bool same_size = true;
    /// Pixels whose values differ by more than the channel tolerance.
    long long differing = 0;
    /// differing / pixel count (1 when the sizes differ).
    double fraction = 0;
    /// Largest absolute difference over all pixels (0..255).
    int max_difference = 0;
};

/// What a test accepts: at most `max_fraction` of the pixels may differ by more than
/// `channel` grey levels.
struct ImageTolerance {
    int channel = 0;
    double max_fraction = 0;
};

/// Counts the differences between `actual` and `expected` beyond `channel` grey levels.
ImageDiff compare_images(const GreyImage& actual, const GreyImage& expected, int channel);

/// The diff picture: white where the pixels agree within `channel`, else dark (255 - |d|,
/// at most 127) so that every failing pixel shows.
GreyImage diff_image(const GreyImage& actual, const GreyImage& expected, int channel);

/// Success when `actual` matches `expected` within `tolerance`. Otherwise writes
/// `<folder>/actual.png`, `expected.png` and `diff.png` (folder created) and fails with the
/// numbers and the folder in the message.
::testing::AssertionResult images_match(const GreyImage& actual, const GreyImage& expected,
                                        const ImageTolerance& tolerance, const std::string& folder);

/// The diff folder of the running test: `root`/<suite>.<test> (slashes of parameterized names
/// replaced by '_').
std::string diff_folder(const std::string& root);

} // namespace hf::render::test
