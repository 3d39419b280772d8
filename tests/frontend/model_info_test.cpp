#include <gtest/gtest.h>

#include "hf2glsl/model_info.hpp"
#include "test_util.hpp"

namespace hf {
namespace {

struct BboxCase {
    const char* text;
    Bbox expected;
};

class BboxSyntax : public ::testing::TestWithParam<BboxCase> {};

TEST_P(BboxSyntax, ParsesPolygonizerConvention) {
    std::string error;
    const auto box = parse_bbox(GetParam().text, error);
    ASSERT_TRUE(box) << error;
    EXPECT_EQ(box->min, GetParam().expected.min);
    EXPECT_EQ(box->max, GetParam().expected.max);
}

INSTANTIATE_TEST_SUITE_P(
    ModelInfo, BboxSyntax,
    ::testing::Values(BboxCase{"10", {{-10, -10, -10}, {10, 10, 10}}},
                      BboxCase{"-1,2", {{-1, -1, -1}, {2, 2, 2}}},
                      BboxCase{"1 2 3", {{-1, -2, -3}, {1, 2, 3}}},
                      BboxCase{"-1,-2,-3,4,5,6", {{-1, -2, -3}, {4, 5, 6}}},
                      BboxCase{"1e15", {{-1e15, -1e15, -1e15}, {1e15, 1e15, 1e15}}},
                      BboxCase{"1e-15,2e-15", {{1e-15, 1e-15, 1e-15}, {2e-15, 2e-15, 2e-15}}}));

struct BadBboxCase {
    const char* text;
    const char* error;
};

class BadBbox : public ::testing::TestWithParam<BadBboxCase> {};

TEST_P(BadBbox, IsRefusedWithAReason) {
    std::string error;
    EXPECT_FALSE(parse_bbox(GetParam().text, error));
    EXPECT_EQ(error, GetParam().error);
}

INSTANTIATE_TEST_SUITE_P(
    ModelInfo, BadBbox,
    ::testing::Values(
        BadBboxCase{"", "the bounding box must be 1, 2, 3 or 6 numbers: expected a list of numbers"},
        BadBboxCase{"1,2,3,4", "the bounding box must be 1, 2, 3 or 6 numbers, not 4"},
        BadBboxCase{"0", "the bounding box is empty or inverted along x"},
        BadBboxCase{"1,1,1,2,0,2", "the bounding box is empty or inverted along y"},
        BadBboxCase{"1,q", "the bounding box must be 1, 2, 3 or 6 numbers: 'q' is not a number"},
        BadBboxCase{"1e300", "the bounding box coordinate -1e+300 is beyond +-1e15 (the GPU "
                             "computes in single precision)"},
        BadBboxCase{"0,0,0,1,2e15,1", "the bounding box coordinate 2e+15 is beyond +-1e15 (the "
                                      "GPU computes in single precision)"},
        BadBboxCase{"1e-16", "the bounding box is too thin along x (2e-16): single precision "
                             "needs a side of at least 1e-15 and at least 1e-6 of the largest "
                             "coordinate"},
        BadBboxCase{"0,0,1024,1,1,1024.0009765625",
                    "the bounding box is too thin along z (0.0009765625): single precision needs "
                    "a side of at least 1e-15 and at least 1e-6 of the largest coordinate"}));

TEST(ModelInfo, CommentsAreRead) {
    const auto result = test::compile_text("-- bbox: 1,2,3\n-- Params: 0.5, 2\n"
                                           "m(x[3], a[2]) { m = a[1]; }\n");
    ASSERT_TRUE(result.ok);
    ASSERT_TRUE(result.info.bbox);
    EXPECT_EQ(result.info.bbox->max[2], 3.0);
    ASSERT_TRUE(result.info.params);
    EXPECT_EQ(*result.info.params, (std::vector<double>{0.5, 2}));
    EXPECT_EQ(result.info.param_count, 2);
    EXPECT_EQ(result.info.object, "m");
}

TEST(ModelInfo, ParamsNoneMeansNoParameters) {
    const auto result = test::compile_text("-- params: None\nm(x[3], a[2]) { m = a[1]; }\n");
    ASSERT_TRUE(result.ok);
    EXPECT_TRUE(result.diagnostics.empty());
    ASSERT_TRUE(result.info.params);
    EXPECT_TRUE(result.info.params->empty());
}

// A comment never makes a program fail: one that does not parse is a warning, and ignored.
TEST(ModelInfo, UnreadableCommentsAreWarnings) {
    const std::string text = "-- bbox: 2,1\n-- params:\nm(x[3], a[1]) { m = 1; }\n";
    const auto result = test::compile_text(text);
    ASSERT_TRUE(result.ok);
    EXPECT_FALSE(result.info.bbox);
    EXPECT_FALSE(result.info.params);
    EXPECT_EQ(format_diagnostics(SourceFile{"test.hf", text}, result.diagnostics),
              "test.hf:1:1: warning: '-- bbox:' comment ignored: the bounding box is empty or "
              "inverted along x\n"
              "  -- bbox: 2,1\n"
              "  ^\n"
              "test.hf:2:1: warning: '-- params:' comment ignored: expected 'none' or numbers "
              "separated by commas\n"
              "  -- params:\n"
              "  ^\n");
}

TEST(ModelInfo, ObjectChoice) {
    const std::string text = "first(x[3], a[1]) { first = 1; }\n"
                             "my_model(x[3], a[1]) { my_model = 2; }\n"
                             "Third(x[3], a[1]) { third = 3; }\n";
    EXPECT_EQ(test::compile_text(text).info.object, "my_model");
    EXPECT_EQ(test::compile_text(text, false, "THIRD").info.object, "third");
    EXPECT_EQ(test::compile_text("a1(x[3], a[1]) { a1 = 1; }\nb1(x[3], a[1]) { b1 = 2; }\n")
                  .info.object,
              "a1");
    const auto missing = test::compile_text(text, false, "nope");
    ASSERT_FALSE(missing.ok);
    EXPECT_EQ(missing.diagnostics[0].message,
              "no object named 'nope' in this file (it defines: first, my_model, third)");
}

} // namespace
} // namespace hf
