#include "tests/render/image_diff.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "host/render/png_io.hpp"

namespace hf::render::test {

ImageDiff compare_images(const GreyImage& actual, const GreyImage& expected, int channel) {
    ImageDiff diff;
    if (actual.width != expected.width || actual.height != expected.height ||
        actual.pixels.size() != expected.pixels.size()) {
        diff.same_size = false;
        diff.fraction = 1;
        return diff;
    }
    for (std::size_t k = 0; k < actual.pixels.size(); ++k) {
        int d = std::abs(static_cast<int>(actual.pixels[k]) - static_cast<int>(expected.pixels[k]));
        diff.max_difference = std::max(diff.max_difference, d);
        if (d > channel) {
            ++diff.differing;
        }
    }
    diff.fraction = actual.pixels.empty() ? 0.0
                                          : static_cast<double>(diff.differing) /
                                                static_cast<double>(actual.pixels.size());
    return diff;
}

GreyImage diff_image(const GreyImage& actual, const GreyImage& expected, int channel) {
    GreyImage out;
    out.width = std::min(actual.width, expected.width);
    out.height = std::min(actual.height, expected.height);
    out.pixels.assign(static_cast<std::size_t>(std::max(0, out.width)) *
                          static_cast<std::size_t>(std::max(0, out.height)),
                      255);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            int d =
                std::abs(static_cast<int>(actual.at(x, y)) - static_cast<int>(expected.at(x, y)));
            if (d > channel) {
                out.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) +
                           static_cast<std::size_t>(x)] =
                    static_cast<std::uint8_t>(std::min(127, 255 - d));
            }
        }
    }
    return out;
}

::testing::AssertionResult images_match(const GreyImage& actual, const GreyImage& expected,
                                        const ImageTolerance& tolerance,
                                        const std::string& folder) {
    ImageDiff diff = compare_images(actual, expected, tolerance.channel);
    if (diff.same_size && diff.fraction <= tolerance.max_fraction) {
        return ::testing::AssertionSuccess();
    }
    std::ostringstream message;
    if (!diff.same_size) {
        message << "image sizes differ: actual " << actual.width << "x" << actual.height
                << ", expected " << expected.width << "x" << expected.height;
    } else {
        message << diff.differing << " pixels (" << diff.fraction * 100.0
                << "%) differ by more than " << tolerance.channel << " (allowed "
                << tolerance.max_fraction * 100.0 << "%), max difference " << diff.max_difference;
    }
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    std::string error;
    bool written =
        !ec && write_png(folder + "/actual.png", actual, error) &&
        write_png(folder + "/expected.png", expected, error) &&
        write_png(folder + "/diff.png", diff_image(actual, expected, tolerance.channel), error);
    if (written) {
        message << "; actual.png, expected.png, diff.png in " << folder;
    } else {
        message << "; could not write the PNGs to " << folder << ": "
                << (ec ? ec.message() : error);
    }
    return ::testing::AssertionFailure() << message.str();
}

std::string diff_folder(const std::string& root) {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name()
                                       : std::string("unknown");
    std::replace(name.begin(), name.end(), '/', '_');
    return root + "/" + name;
}

} // namespace hf::render::test
