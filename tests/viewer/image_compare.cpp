// image_compare ACTUAL.png EXPECTED.png CHANNEL MAX_FRACTION DIFF_FOLDER: the render tests'
// image comparison (tests/render/image_diff.hpp) as a command, for the viewer's test script.
// Compares R, G and B (a grey PNG is its grey in all three): prints the numbers and exits 0 when
// at most MAX_FRACTION of the pixels differ by more than CHANNEL levels in any channel;
// otherwise writes actual.png, expected.png and diff.png (their grey) into DIFF_FOLDER and exits
// 1. Exits 2 when a file is not a PNG or the arguments are wrong.

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "host/render/png_io.hpp"
#include "tests/render/image_diff.hpp"

namespace {

/// Pixels of two same-sized RGB images whose R, G or B differ by more than `channel`, and the
/// largest difference.
hf::render::test::ImageDiff compare_rgb(const hf::render::ColourImage& a,
                                        const hf::render::ColourImage& b, int channel) {
    hf::render::test::ImageDiff diff;
    if (a.width != b.width || a.height != b.height) {
        diff.same_size = false;
        diff.fraction = 1;
        return diff;
    }
    for (std::size_t k = 0; k < a.pixel_count(); ++k) {
        int largest = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            largest = std::max(largest, std::abs(int(a.rgb[3 * k + c]) - int(b.rgb[3 * k + c])));
        }
        diff.max_difference = std::max(diff.max_difference, largest);
        diff.differing += largest > channel ? 1 : 0;
    }
    diff.fraction = a.pixel_count() > 0
                        ? static_cast<double>(diff.differing) / static_cast<double>(a.pixel_count())
                        : 0.0;
    return diff;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 6) {
        std::cerr << "usage: image_compare ACTUAL.png EXPECTED.png CHANNEL MAX_FRACTION "
                     "DIFF_FOLDER\n";
        return 2;
    }
    std::string error;
    const std::optional<hf::render::ColourImage> actual = hf::render::read_png_rgb(argv[1], error);
    const std::optional<hf::render::ColourImage> expected =
        actual ? hf::render::read_png_rgb(argv[2], error) : std::nullopt;
    if (!actual || !expected) {
        std::cerr << "image_compare: " << error << "\n";
        return 2;
    }
    const int channel = std::atoi(argv[3]);
    const double max_fraction = std::atof(argv[4]);
    const hf::render::test::ImageDiff diff = compare_rgb(*actual, *expected, channel);
    if (diff.same_size && diff.fraction <= max_fraction) {
        std::cout << diff.differing << " pixels differ by more than " << channel
                  << " (max difference " << diff.max_difference << ")\n";
        return 0;
    }
    if (!diff.same_size) {
        std::cout << "the sizes differ: " << actual->width << "x" << actual->height << " and "
                  << expected->width << "x" << expected->height << "\n";
    } else {
        std::cout << diff.differing << " pixels (" << diff.fraction << ") differ by more than "
                  << channel << " in some channel, more than " << max_fraction << "\n";
    }
    const std::optional<hf::render::GreyImage> actual_grey = hf::render::read_png(argv[1], error);
    const std::optional<hf::render::GreyImage> expected_grey = hf::render::read_png(argv[2], error);
    if (actual_grey && expected_grey) {
        hf::render::test::ImageTolerance tolerance;
        tolerance.channel = 0;
        tolerance.max_fraction = 0;
        (void)hf::render::test::images_match(*actual_grey, *expected_grey, tolerance, argv[5]);
    }
    return 1;
}
