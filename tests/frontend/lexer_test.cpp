#include <gtest/gtest.h>

#include "hf2glsl/lexer.hpp"

namespace hf {
namespace {

std::string kinds(const std::string& text, DiagnosticSink& sink) {
    std::string out;
    for (const Token& token : lex(text, sink)) {
        out += std::string(token_kind_name(token.kind));
        if (token.kind == TokenKind::Identifier || token.kind == TokenKind::Number) {
            out += ":" + token.text;
        }
        out += " ";
    }
    return out;
}

struct LexCase {
    const char* text;
    const char* tokens;
};

class LexerCases : public ::testing::TestWithParam<LexCase> {};

TEST_P(LexerCases, TokenSequence) {
    DiagnosticSink sink;
    EXPECT_EQ(kinds(GetParam().text, sink), GetParam().tokens) << GetParam().text;
    EXPECT_FALSE(sink.has_errors());
}

INSTANTIATE_TEST_SUITE_P(
    Lexer, LexerCases,
    ::testing::Values(
        LexCase{"HfSphere", "identifier:hfsphere end of file "},
        LexCase{"a--b", "identifier:a end of file "},
        LexCase{"a - -b", "identifier:a '-' '-' identifier:b end of file "},
        LexCase{"x /= 1", "identifier:x '/=' number:1 end of file "},
        LexCase{"<= >= < > = /", "'<=' '>=' '<' '>' '=' '/' end of file "},
        LexCase{".5 5. 1e5 1.5E-3", "number:.5 number:5. number:1e5 number:1.5E-3 end of file "},
        LexCase{"IF Then ELSE endif WHILE loop EndLoop", "'if' 'then' 'else' 'endif' 'while' "
                                                         "'loop' 'endloop' end of file "},
        LexCase{"a\r\nb", "identifier:a identifier:b end of file "},
        LexCase{"| & \\ @ ~ ^", "'|' '&' '\\' '@' '~' '^' end of file "},
        LexCase{"x_1 y2", "identifier:x_1 identifier:y2 end of file "}));

TEST(Lexer, NumberValues) {
    DiagnosticSink sink;
    const auto tokens = lex(".5 5. 1e05 2.5e+1", sink);
    ASSERT_EQ(tokens.size(), 5u);
    EXPECT_DOUBLE_EQ(tokens[0].number, 0.5);
    EXPECT_DOUBLE_EQ(tokens[1].number, 5.0);
    EXPECT_DOUBLE_EQ(tokens[2].number, 1e5);
    EXPECT_DOUBLE_EQ(tokens[3].number, 25.0);
}

struct LexErrorCase {
    const char* text;
    const char* message;
};

class LexerErrors : public ::testing::TestWithParam<LexErrorCase> {};

TEST_P(LexerErrors, Message) {
    DiagnosticSink sink;
    lex(GetParam().text, sink);
    ASSERT_EQ(sink.diagnostics().size(), 1u) << GetParam().text;
    EXPECT_EQ(sink.diagnostics()[0].message, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Lexer, LexerErrors,
    ::testing::Values(LexErrorCase{"a $ b", "unexpected character '$'"},
                      LexErrorCase{"1e", "malformed number '1e': the exponent needs digits"},
                      LexErrorCase{"\"abc", "string is not closed: '\"' expected before the end "
                                            "of the line"},
                      LexErrorCase{"1e39", "number '1e39' is too large (the largest is 3.4e38, "
                                           "as in GLSL floats)"},
                      LexErrorCase{"\xc3\xa9", "unexpected character byte 0xC3"}));

TEST(Lexer, OffsetsPointAtTokens) {
    DiagnosticSink sink;
    const auto tokens = lex("ab  (c", sink);
    EXPECT_EQ(tokens[0].offset, 0u);
    EXPECT_EQ(tokens[1].offset, 4u);
    EXPECT_EQ(tokens[2].offset, 5u);
}

} // namespace
} // namespace hf
