// PNG encoding round trip, and the image comparison used by the render tests.
#include <filesystem>

#include <gtest/gtest.h>

#include "host/render/png_io.hpp"
#include "tests/render/image_diff.hpp"
#include "tests/render/render_test_util.hpp"

namespace hf::render::test {
namespace {

GreyImage gradient_image(int width, int height) {
    GreyImage image;
    image.width = width;
    image.height = height;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.pixels.push_back(static_cast<std::uint8_t>((x * 7 + y * 13) % 256));
        }
    }
    return image;
}

TEST(PngIo, RoundTrip) {
    const GreyImage image = gradient_image(37, 21);
    const std::vector<std::uint8_t> bytes = encode_png(image);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes[1], 'P');
    std::string error;
    const std::optional<GreyImage> back = decode_png(bytes, error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->width, 37);
    EXPECT_EQ(back->height, 21);
    EXPECT_TRUE(back->pixels == image.pixels);
}

TEST(PngIo, RejectsWhatIsNotAPng) {
    std::string error;
    const std::vector<std::uint8_t> junk{1, 2, 3, 4};
    EXPECT_FALSE(decode_png(junk, error));
    EXPECT_FALSE(error.empty());
    EXPECT_TRUE(encode_png(GreyImage{}).empty());
}

TEST(ImageDiff, CountsBeyondTheTolerance) {
    GreyImage a = gradient_image(10, 10);
    GreyImage b = a;
    b.pixels[3] = static_cast<std::uint8_t>(b.pixels[3] + 2);
    b.pixels[7] = static_cast<std::uint8_t>(b.pixels[7] ^ 0x80);
    const ImageDiff diff = compare_images(a, b, 2);
    EXPECT_TRUE(diff.same_size);
    EXPECT_EQ(diff.differing, 1);
    EXPECT_DOUBLE_EQ(diff.fraction, 0.01);
    EXPECT_EQ(diff.max_difference, 128);
    EXPECT_TRUE(images_match(a, b, ImageTolerance{2, 0.01}, diff_folder(diff_root())));
}

TEST(ImageDiff, FailureWritesThePictures) {
    GreyImage a = gradient_image(10, 10);
    GreyImage b = a;
    b.pixels[0] = static_cast<std::uint8_t>(b.pixels[0] + 50);
    const std::string folder = diff_folder(diff_root());
    std::filesystem::remove_all(folder);
    const ::testing::AssertionResult result = images_match(a, b, ImageTolerance{0, 0}, folder);
    EXPECT_FALSE(result);
    EXPECT_NE(std::string(result.message()).find("1 pixels (1%) differ by more than 0"),
              std::string::npos)
        << result.message();
    for (const char* name : {"actual.png", "expected.png", "diff.png"}) {
        EXPECT_TRUE(std::filesystem::exists(folder + "/" + name)) << name;
    }
    std::string error;
    const std::optional<GreyImage> diff = read_png(folder + "/diff.png", error);
    ASSERT_TRUE(diff) << error;
    EXPECT_LE(diff->at(0, 0), 127);
    EXPECT_EQ(diff->at(1, 0), 255);
    std::filesystem::remove_all(folder);

    GreyImage small = gradient_image(5, 5);
    EXPECT_FALSE(compare_images(a, small, 0).same_size);
}

} // namespace
} // namespace hf::render::test
