#pragma once
// Source text -> tokens.

#include <string_view>
#include <vector>

#include "hf2glsl/diagnostics.hpp"
#include "hf2glsl/token.hpp"

namespace hf {

/// Longest identifier the reference scanner accepts.
inline constexpr std::size_t k_max_identifier_length = 256;

/// Splits `text` into tokens, always ending with one End token. Whitespace is space, tab, "\n"
/// and "\r" (so CRLF files work); `--` starts a comment to the end of the line. Unknown
/// characters, malformed numbers and unterminated strings are reported to `sink` and skipped.
std::vector<Token> lex(std::string_view text, DiagnosticSink& sink);

/// One line per token: "line:col kind text", for --dump-tokens.
std::string dump_tokens(std::string_view text, const std::vector<Token>& tokens);

} // namespace hf
