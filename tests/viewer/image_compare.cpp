// image_compare ACTUAL.png EXPECTED.png CHANNEL MAX_FRACTION DIFF_FOLDER: the render tests'
// image comparison (tests/render/image_diff.hpp) as a command, for the viewer's test script.
// Prints the numbers and exits 0 when at most MAX_FRACTION of the pixels differ by more than
// CHANNEL grey levels; otherwise writes actual.png, expected.png and diff.png into DIFF_FOLDER
// and exits 1. Exits 2 when a file is not a PNG or the arguments are wrong.

#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "host/render/png_io.hpp"
#include "tests/render/image_diff.hpp"

int main(int argc, char** argv) {
    if (argc != 6) {
        std::cerr << "usage: image_compare ACTUAL.png EXPECTED.png CHANNEL MAX_FRACTION "
                     "DIFF_FOLDER\n";
        return 2;
    }
    std::string error;
    const std::optional<hf::render::GreyImage> actual = hf::render::read_png(argv[1], error);
    const std::optional<hf::render::GreyImage> expected =
        actual ? hf::render::read_png(argv[2], error) : std::nullopt;
    if (!actual || !expected) {
        std::cerr << "image_compare: " << error << "\n";
        return 2;
    }
    hf::render::test::ImageTolerance tolerance;
    tolerance.channel = std::atoi(argv[3]);
    tolerance.max_fraction = std::atof(argv[4]);
    const hf::render::test::ImageDiff diff =
        hf::render::test::compare_images(*actual, *expected, tolerance.channel);
    const ::testing::AssertionResult match =
        hf::render::test::images_match(*actual, *expected, tolerance, argv[5]);
    if (match) {
        std::cout << diff.differing << " pixels differ by more than " << tolerance.channel
                  << " (max difference " << diff.max_difference << ")\n";
        return 0;
    }
    std::cout << match.message() << "\n";
    return 1;
}
