#pragma once
// Source text -> tokens.

#include <string_view>
#include <vector>

#include "hf2glsl/diagnostics.hpp"
#include "hf2glsl/token.hpp"

namespace hf {

/// Longest identifier the reference scanner accepts.
inline constexpr std::size_t k_max_identifier_length = 256;

/// Most tokens one file may have (about 4 MB of dense code). Every later stage, and the GPU
/// driver compiling the shader, grows with the token count: a 50 MB model took minutes and
/// gigabytes before this limit.
inline constexpr std::size_t k_max_tokens = std::size_t{1} << 20;

/// Splits `text` into tokens, always ending with one End token. Whitespace is space, tab, "\n"
/// and "\r" (so CRLF files work); `--` starts a comment to the end of the line. Unknown
/// characters, malformed numbers and unterminated strings are reported to `sink` and skipped.
/// At a token past k_max_tokens it reports one error and stops (see lexed_whole_text).
std::vector<Token> lex(std::string_view text, DiagnosticSink& sink);

/// False when lex() stopped at the token limit (it reported the error; the End token then sits
/// at the first token not kept, not at the end of `text`).
bool lexed_whole_text(std::string_view text, const std::vector<Token>& tokens);

/// One line per token: "line:col kind text", for --dump-tokens.
std::string dump_tokens(std::string_view text, const std::vector<Token>& tokens);

} // namespace hf
