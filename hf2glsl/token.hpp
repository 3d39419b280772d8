#pragma once
// Tokens of the HyperFun language (GRAMMAR.md, "Lexical").

#include <cstddef>
#include <string>
#include <string_view>

namespace hf {

enum class TokenKind {
    Number,
    Identifier, ///< lower-cased; includes the header arrays x, a, s and library names
    String,
    // reserved words
    KwArray,
    KwIf,
    KwThen,
    KwElse,
    KwEndif,
    KwWhile,
    KwLoop,
    KwEndloop,
    KwAnd,
    KwOr,
    KwNot,
    KwXor,
    // operators and punctuation
    Caret,
    Plus,
    Minus,
    Tilde,
    Slash,
    Star,
    Ampersand,
    Pipe,
    Backslash,
    At,
    Comma,
    Semicolon,
    Equal,
    LeftParen,
    RightParen,
    LeftBracket,
    RightBracket,
    LeftBrace,
    RightBrace,
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
    NotEqual,
    End,
};

/// One token. `text` is the lexeme (lower-cased for identifiers and reserved words, the
/// contents without quotes for strings); `offset` is the byte offset of its first character.
struct Token {
    TokenKind kind = TokenKind::End;
    std::string text;
    double number = 0.0;
    std::size_t offset = 0;
};

/// Name of a token kind for messages and --dump-tokens ("number", "'('", "'endif'").
std::string_view token_kind_name(TokenKind kind);

} // namespace hf
