// A few checker behaviours that are not single diagnostics; tests/spec/ holds the error cases.

#include <gtest/gtest.h>

#include "hf2glsl/checked_program.hpp"
#include "test_util.hpp"

namespace hf {
namespace {

TEST(Checker, CollectsSeveralErrors) {
    const std::string text = "m(x[3], a[1]) {\n  b = nope;\n  c = hfSphere(x);\n  m = zz;\n}\n";
    const auto result = test::compile_text(text);
    EXPECT_EQ(test::diagnostics_text(result, text),
              "2:7: unknown name 'nope'\n"
              "3:7: hfSphere takes 3 arguments but 1 were given\n"
              "4:7: unknown name 'zz'\n");
}

TEST(Checker, ProvenReadsNeedNoRuntimeCheck) {
    const auto result = test::compile_text(
        "m(x[3], a[1]) { array v[3]; v[1] = 1; v[2] = 2; t = 1;\n"
        "if x[1] > 0 then u = 1; else u = 2; endif;\n"
        "if x[2] > 0 then w = 1; endif;\n"
        "m = v[1] + v[2] + t + u + w; }\n");
    ASSERT_TRUE(result.ok);
    const ObjectLayout& layout = result.program->layouts[0];
    ASSERT_EQ(layout.scalars.size(), 3u);
    EXPECT_FALSE(layout.scalars[0].tracked); // t
    EXPECT_FALSE(layout.scalars[1].tracked); // u: both branches assign it
    EXPECT_TRUE(layout.scalars[2].tracked);  // w: only one branch does
    EXPECT_FALSE(layout.arrays[3].tracked);  // v: reads only of assigned elements
}

TEST(Checker, ArrayFilledInALoopIsTracked) {
    const auto result = test::compile_text(
        "m(x[3], a[1]) { array v[3]; i = 1; while i <= 3 loop v[i] = i; i = i + 1; endloop;\n"
        "m = v[2]; }\n");
    ASSERT_TRUE(result.ok);
    EXPECT_TRUE(result.program->layouts[0].arrays[3].tracked);
}

} // namespace
} // namespace hf
