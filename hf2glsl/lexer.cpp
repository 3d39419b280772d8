#include "hf2glsl/lexer.hpp"

#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

namespace hf {

std::string_view token_kind_name(TokenKind kind) {
    switch (kind) {
    case TokenKind::Number: return "number";
    case TokenKind::Identifier: return "identifier";
    case TokenKind::String: return "string";
    case TokenKind::KwArray: return "'array'";
    case TokenKind::KwIf: return "'if'";
    case TokenKind::KwThen: return "'then'";
    case TokenKind::KwElse: return "'else'";
    case TokenKind::KwEndif: return "'endif'";
    case TokenKind::KwWhile: return "'while'";
    case TokenKind::KwLoop: return "'loop'";
    case TokenKind::KwEndloop: return "'endloop'";
    case TokenKind::KwAnd: return "'and'";
    case TokenKind::KwOr: return "'or'";
    case TokenKind::KwNot: return "'not'";
    case TokenKind::KwXor: return "'xor'";
    case TokenKind::Caret: return "'^'";
    case TokenKind::Plus: return "'+'";
    case TokenKind::Minus: return "'-'";
    case TokenKind::Tilde: return "'~'";
    case TokenKind::Slash: return "'/'";
    case TokenKind::Star: return "'*'";
    case TokenKind::Ampersand: return "'&'";
    case TokenKind::Pipe: return "'|'";
    case TokenKind::Backslash: return "'\\'";
    case TokenKind::At: return "'@'";
    case TokenKind::Comma: return "','";
    case TokenKind::Semicolon: return "';'";
    case TokenKind::Equal: return "'='";
    case TokenKind::LeftParen: return "'('";
    case TokenKind::RightParen: return "')'";
    case TokenKind::LeftBracket: return "'['";
    case TokenKind::RightBracket: return "']'";
    case TokenKind::LeftBrace: return "'{'";
    case TokenKind::RightBrace: return "'}'";
    case TokenKind::Less: return "'<'";
    case TokenKind::LessEqual: return "'<='";
    case TokenKind::Greater: return "'>'";
    case TokenKind::GreaterEqual: return "'>='";
    case TokenKind::NotEqual: return "'/='";
    case TokenKind::End: return "end of file";
    }
    return "token";
}

namespace {

struct ReservedWord {
    std::string_view word;
    TokenKind kind;
};

constexpr ReservedWord k_reserved_words[] = {
    {"array", TokenKind::KwArray}, {"if", TokenKind::KwIf},       {"then", TokenKind::KwThen},
    {"else", TokenKind::KwElse},   {"endif", TokenKind::KwEndif}, {"while", TokenKind::KwWhile},
    {"loop", TokenKind::KwLoop},   {"endloop", TokenKind::KwEndloop}, {"and", TokenKind::KwAnd},
    {"or", TokenKind::KwOr},       {"not", TokenKind::KwNot},     {"xor", TokenKind::KwXor},
};

bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
  public:
    Lexer(std::string_view text, DiagnosticSink& sink) : text_(text), sink_(sink) {}

    std::vector<Token> run() {
        std::vector<Token> tokens;
        for (;;) {
            skip_space_and_comments();
            if (pos_ >= text_.size()) {
                break;
            }
            const std::size_t start = pos_;
            if (tokens.size() == k_max_tokens) {
                sink_.error(start, "the model is too large: more than " +
                                       std::to_string(k_max_tokens) +
                                       " tokens (names, numbers and symbols)");
                tokens.push_back({TokenKind::End, "", 0.0, start});
                return tokens;
            }
            const char c = text_[pos_];
            if (is_letter(c)) {
                tokens.push_back(identifier(start));
            } else if (is_digit(c) || (c == '.' && pos_ + 1 < text_.size() &&
                                       is_digit(text_[pos_ + 1]))) {
                if (auto token = number(start)) {
                    tokens.push_back(*token);
                }
            } else if (c == '"') {
                if (auto token = string_literal(start)) {
                    tokens.push_back(*token);
                }
            } else if (auto kind = punctuation()) {
                tokens.push_back({*kind, std::string(text_.substr(start, pos_ - start)), 0.0,
                                  start});
            } else {
                report_unknown_character(start);
            }
        }
        tokens.push_back({TokenKind::End, "", 0.0, text_.size()});
        return tokens;
    }

  private:
    void skip_space_and_comments() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                ++pos_;
            } else if (c == '-' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '-') {
                while (pos_ < text_.size() && text_[pos_] != '\n') {
                    ++pos_;
                }
            } else {
                break;
            }
        }
    }

    Token identifier(std::size_t start) {
        while (pos_ < text_.size() &&
               (is_letter(text_[pos_]) || is_digit(text_[pos_]) || text_[pos_] == '_')) {
            ++pos_;
        }
        std::string word(text_.substr(start, pos_ - start));
        for (char& ch : word) {
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        }
        if (word.size() > k_max_identifier_length) {
            sink_.error(start, "identifier is longer than " +
                                   std::to_string(k_max_identifier_length) + " characters");
        }
        for (const ReservedWord& reserved : k_reserved_words) {
            if (reserved.word == word) {
                return {reserved.kind, word, 0.0, start};
            }
        }
        return {TokenKind::Identifier, word, 0.0, start};
    }

    // digits[.digits][(e|E)[+|-]digits], also ".5" and "5.". Leading zeros and exponents such
    // as 1e05, which the reference rejects, are accepted (GRAMMAR.md allows a friendlier lexer).
    std::optional<Token> number(std::size_t start) {
        while (pos_ < text_.size() && is_digit(text_[pos_])) {
            ++pos_;
        }
        if (pos_ < text_.size() && text_[pos_] == '.') {
            ++pos_;
            while (pos_ < text_.size() && is_digit(text_[pos_])) {
                ++pos_;
            }
        }
        if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            std::size_t exponent = pos_ + 1;
            if (exponent < text_.size() && (text_[exponent] == '+' || text_[exponent] == '-')) {
                ++exponent;
            }
            if (exponent < text_.size() && is_digit(text_[exponent])) {
                pos_ = exponent;
                while (pos_ < text_.size() && is_digit(text_[pos_])) {
                    ++pos_;
                }
            } else {
                pos_ = exponent;
                sink_.error(start, "malformed number '" +
                                       std::string(text_.substr(start, pos_ - start)) +
                                       "': the exponent needs digits");
                return std::nullopt;
            }
        }
        const std::string_view lexeme = text_.substr(start, pos_ - start);
        std::string digits(lexeme);
        if (digits.front() == '.') {
            digits.insert(digits.begin(), '0');
        }
        double value = 0.0;
        const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (result.ec != std::errc() || !std::isfinite(value) || value > FLT_MAX) {
            sink_.error(start, "number '" + std::string(lexeme) +
                                   "' is too large (the largest is 3.4e38, as in GLSL floats)");
            return std::nullopt;
        }
        return Token{TokenKind::Number, std::string(lexeme), value, start};
    }

    std::optional<Token> string_literal(std::size_t start) {
        ++pos_;
        const std::size_t content = pos_;
        while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') {
            ++pos_;
        }
        if (pos_ >= text_.size() || text_[pos_] != '"') {
            sink_.error(start, "string is not closed: '\"' expected before the end of the line");
            return std::nullopt;
        }
        Token token{TokenKind::String, std::string(text_.substr(content, pos_ - content)), 0.0,
                    start};
        ++pos_;
        return token;
    }

    std::optional<TokenKind> punctuation() {
        const char c = text_[pos_];
        const char next = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
        auto take = [this](std::size_t length, TokenKind kind) {
            pos_ += length;
            return kind;
        };
        switch (c) {
        case '^': return take(1, TokenKind::Caret);
        case '+': return take(1, TokenKind::Plus);
        case '-': return take(1, TokenKind::Minus);
        case '~': return take(1, TokenKind::Tilde);
        case '*': return take(1, TokenKind::Star);
        case '&': return take(1, TokenKind::Ampersand);
        case '|': return take(1, TokenKind::Pipe);
        case '\\': return take(1, TokenKind::Backslash);
        case '@': return take(1, TokenKind::At);
        case ',': return take(1, TokenKind::Comma);
        case ';': return take(1, TokenKind::Semicolon);
        case '=': return take(1, TokenKind::Equal);
        case '(': return take(1, TokenKind::LeftParen);
        case ')': return take(1, TokenKind::RightParen);
        case '[': return take(1, TokenKind::LeftBracket);
        case ']': return take(1, TokenKind::RightBracket);
        case '{': return take(1, TokenKind::LeftBrace);
        case '}': return take(1, TokenKind::RightBrace);
        case '/': return next == '=' ? take(2, TokenKind::NotEqual) : take(1, TokenKind::Slash);
        case '<': return next == '=' ? take(2, TokenKind::LessEqual) : take(1, TokenKind::Less);
        case '>':
            return next == '=' ? take(2, TokenKind::GreaterEqual) : take(1, TokenKind::Greater);
        default: return std::nullopt;
        }
    }

    void report_unknown_character(std::size_t start) {
        const unsigned char c = static_cast<unsigned char>(text_[start]);
        // Skip a whole UTF-8 sequence so one character gives one message.
        std::size_t length = 1;
        if (c >= 0xC0) {
            while (start + length < text_.size() &&
                   (static_cast<unsigned char>(text_[start + length]) & 0xC0) == 0x80) {
                ++length;
            }
        }
        std::string shown;
        if (c >= 0x20 && c < 0x7F) {
            shown = "'" + std::string(1, static_cast<char>(c)) + "'";
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02X", c);
            shown = std::string("byte ") + hex;
        }
        sink_.error(start, "unexpected character " + shown);
        pos_ = start + length;
    }

    std::string_view text_;
    DiagnosticSink& sink_;
    std::size_t pos_ = 0;
};

} // namespace

std::vector<Token> lex(std::string_view text, DiagnosticSink& sink) {
    return Lexer(text, sink).run();
}

bool lexed_whole_text(std::string_view text, const std::vector<Token>& tokens) {
    return !tokens.empty() && tokens.back().offset == text.size();
}

std::string dump_tokens(std::string_view text, const std::vector<Token>& tokens) {
    std::string out;
    for (const Token& token : tokens) {
        const LineColumn where = line_column(text, token.offset);
        out += std::to_string(where.line) + ":" + std::to_string(where.column) + " " +
               std::string(token_kind_name(token.kind));
        if (token.kind == TokenKind::Number || token.kind == TokenKind::Identifier ||
            token.kind == TokenKind::String) {
            out += " " + token.text;
        }
        out += "\n";
    }
    return out;
}

} // namespace hf
