#pragma once
// JSON text for the commands' machine-readable output (--stats, bench.json).

#include <string>

namespace hf::tool {

/// `text` as a JSON string literal, quotes included; quotes, backslashes and control characters
/// escaped.
std::string json_quoted(const std::string& text);

} // namespace hf::tool
