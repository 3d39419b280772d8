#include <cmath>

#include <gtest/gtest.h>

#include "hf2glsl/lexer.hpp"
#include "hf2glsl/parser.hpp"
#include "hf2glsl/runtime.hpp"
#include "test_util.hpp"

namespace hf {
namespace {

// Precedence and associativity, checked by value: each case says how the reference groups it.
struct PrecedenceCase {
    const char* expression;
    double expected;
    const char* meaning;
};

class Precedence : public ::testing::TestWithParam<PrecedenceCase> {};

TEST_P(Precedence, GroupsAsTheReference) {
    const PrecedenceCase& c = GetParam();
    // x = (3, 0.5, -1); f, g, h are sample field values.
    const std::string body = "f = 2; g = -3; h = 0.5;\nmy_model = " + std::string(c.expression) + ";";
    EXPECT_NEAR(test::eval_body(body, {3.0, 0.5, -1.0}), c.expected, 1e-12)
        << c.expression << " should mean " << c.meaning;
}

double uni(double a, double b) { return a + b + std::sqrt(a * a + b * b); }
double inter(double a, double b) { return a + b - std::sqrt(a * a + b * b); }
double sub(double a, double b) { return a - b - std::sqrt(a * a + b * b); }

INSTANTIATE_TEST_SUITE_P(
    Parser, Precedence,
    ::testing::Values(
        PrecedenceCase{"-x[1]^2", 9.0, "(-x)^2"},
        PrecedenceCase{"-2^2", 4.0, "(-2)^2"},
        PrecedenceCase{"2^3^2", 64.0, "(2^3)^2, left-associative"},
        PrecedenceCase{"f | g & h", inter(uni(2, -3), 0.5), "(f | g) & h"},
        PrecedenceCase{"f & g | h", uni(inter(2, -3), 0.5), "(f & g) | h"},
        PrecedenceCase{"f | g - 1", uni(2, -3) - 1, "(f | g) - 1"},
        PrecedenceCase{"f - g | h", uni(2 - -3, 0.5), "(f - g) | h"},
        PrecedenceCase{"f \\ g @ h", inter(sub(2, -3), 0.5), "(f \\ g) @ h"},
        PrecedenceCase{"f | g * h", uni(2, -1.5), "f | (g * h): * binds tighter"},
        PrecedenceCase{"2 + 3 * 4", 14.0, "2 + (3 * 4)"},
        PrecedenceCase{"2 * 3 ^ 2", 18.0, "2 * (3 ^ 2)"},
        PrecedenceCase{"1 - 2 - 3", -4.0, "(1 - 2) - 3"},
        PrecedenceCase{"8 / 4 / 2", 1.0, "(8 / 4) / 2"},
        PrecedenceCase{"~f + 1", -1.0, "(~f) + 1"},
        PrecedenceCase{"-f ^ 2 * 2", 8.0, "((-f)^2) * 2"},
        PrecedenceCase{"2 ^ -1", 0.5, "2 ^ (-1)"},
        PrecedenceCase{"+-+2", -2.0, "unary operators nest"}));

struct ConditionCase {
    const char* condition;
    bool taken;
};

class Conditions : public ::testing::TestWithParam<ConditionCase> {};

TEST_P(Conditions, Truth) {
    const std::string body = std::string("b = 2; c = 0;\nif ") + GetParam().condition +
                             " then r = 1; else r = 0; endif;\nmy_model = r;";
    EXPECT_EQ(test::eval_body(body), GetParam().taken ? 1.0 : 0.0) << GetParam().condition;
}

INSTANTIATE_TEST_SUITE_P(
    Parser, Conditions,
    ::testing::Values(ConditionCase{"b > 1", true}, ConditionCase{"b < 1", false},
                      ConditionCase{"b >= 2", true}, ConditionCase{"b <= 1.5", false},
                      ConditionCase{"b = 2.0000001", true}, // = compares within EPS
                      ConditionCase{"b /= 2", false}, ConditionCase{"b /= 3", true},
                      ConditionCase{"not c", true}, ConditionCase{"not b", false},
                      ConditionCase{"not b > 1", false}, // (not b) > 1 = 0 > 1
                      ConditionCase{"not c > 0.5", true}, // (not c) > 0.5 = 1 > 0.5
                      ConditionCase{"b > 1 and c > 1", false}, ConditionCase{"b > 1 or c > 1", true},
                      ConditionCase{"c > 1 or b > 1 and c > 1", false}, // left to right
                      ConditionCase{"(b > 1)", true}, ConditionCase{"(b + 1) * 2 > 5", true},
                      ConditionCase{"((b > 1) and (c < 1))", true}, ConditionCase{"b", true},
                      ConditionCase{"1 < 2 < 3", true}, // (1 < 2) < 3 = 1 < 3
                      ConditionCase{"3 > 2 > 1", false}));

TEST(Parser, DumpShowsTreeShape) {
    DiagnosticSink sink;
    const auto tokens = lex("m(x[3],a[1]){ array c[2]; c = [1, -2]; m = -x[1]^2 | c[2]; }", sink);
    const Program program = parse(tokens, sink);
    EXPECT_FALSE(sink.has_errors());
    EXPECT_EQ(dump_ast(program), "object m (x[3], a[1])\n"
                                 "  array c[2]\n"
                                 "  assign-list c [1, -2]\n"
                                 "  assign m\n"
                                 "    binary |\n"
                                 "      binary ^\n"
                                 "        unary -\n"
                                 "          element x\n"
                                 "            number 1\n"
                                 "        number 2\n"
                                 "      element c\n"
                                 "        number 2\n");
}

TEST(Parser, ManyObjectsAndSHeader) {
    DiagnosticSink sink;
    const auto tokens = lex("one(x[3], a[2], s[4]) { one = 1; }\ntwo(x[3], a[1]) { two = 2; }",
                            sink);
    const Program program = parse(tokens, sink);
    ASSERT_EQ(program.objects.size(), 2u);
    EXPECT_EQ(program.objects[0].a_length, 2);
    EXPECT_EQ(program.objects[0].s_length, 4);
    EXPECT_TRUE(program.objects[0].has_s);
    EXPECT_EQ(program.objects[1].s_length, 1);
    EXPECT_FALSE(program.objects[1].has_s);
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
    const std::string text = "m(x[3],a[1]){ m = " + std::string(10000, '(') + "1" +
                             std::string(10000, ')') + "; }";
    const CompileResult result = test::compile_text(text);
    ASSERT_FALSE(result.ok);
    EXPECT_EQ(result.diagnostics[0].message, "nesting is too deep (more than 256 levels)");
}

TEST(Parser, LongChainIsAnErrorNotACrash) {
    std::string chain = "1";
    for (int i = 0; i < 100000; ++i) {
        chain += "+1";
    }
    const CompileResult result = test::compile_text("m(x[3],a[1]){ m = " + chain + "; }");
    ASSERT_FALSE(result.ok);
    EXPECT_EQ(result.diagnostics[0].message,
              "expression is too long or too deeply nested (more than 4096 operators in a chain)");
}

// An object left open: the error at the end of the last line (a place in the file), then a
// note at the '{' that was never closed, as compilers print them.
TEST(Parser, UnclosedObjectPointsAtItsBrace) {
    for (const std::string line_end : {"\n", "\r\n"}) {
        const std::string text =
            "m(x[3], a[1])" + line_end + "{" + line_end + "  m = 1;" + line_end;
        const CompileResult result = test::compile_text(text);
        ASSERT_FALSE(result.ok);
        EXPECT_EQ(format_diagnostics(SourceFile{"open.hf", text}, result.diagnostics),
                  "open.hf:3:9: error: expected '}' to close object 'm' but found end of file\n"
                  "    m = 1;\n"
                  "          ^\n"
                  "open.hf:2:1: note: the '{' of object 'm' is never closed\n"
                  "  {\n"
                  "  ^\n");
    }
}

} // namespace
} // namespace hf
