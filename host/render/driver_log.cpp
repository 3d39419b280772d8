#include "host/render/driver_log.hpp"

#include <cctype>
#include <set>
#include <utility>
#include <vector>

#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/glsl_emitter.hpp"

namespace hf::render {

namespace {

/// Reads a decimal number at `at` and moves past it; nullopt (and `at` unchanged) when there is
/// none or it is absurdly long.
std::optional<int> read_number(std::string_view text, std::size_t& at) {
    std::size_t end = at;
    int value = 0;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end])) != 0 &&
           end - at < 9) {
        value = value * 10 + (text[end] - '0');
        ++end;
    }
    if (end == at || (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end])))) {
        return std::nullopt;
    }
    at = end;
    return value;
}

/// Moves past `expected` at `at`; false (and `at` unchanged) when it is not there.
bool skip(std::string_view text, std::size_t& at, std::string_view expected) {
    if (text.substr(at, expected.size()) != expected) {
        return false;
    }
    at += expected.size();
    return true;
}

void skip_spaces(std::string_view text, std::size_t& at) {
    while (at < text.size() && text[at] == ' ') {
        ++at;
    }
}

/// "error" / "warning" (any case) at `at`, then an optional code ("C1008") and a colon.
std::optional<bool> read_severity(std::string_view text, std::size_t& at) {
    std::string word;
    std::size_t end = at;
    while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end])) != 0) {
        word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[end])));
        ++end;
    }
    if (word != "error" && word != "warning") {
        return std::nullopt;
    }
    skip_spaces(text, end);
    while (end < text.size() && std::isalnum(static_cast<unsigned char>(text[end])) != 0) {
        ++end;
    }
    skip_spaces(text, end);
    if (!skip(text, end, ":")) {
        return std::nullopt;
    }
    at = end;
    return word == "error";
}

std::string rest_of(std::string_view text, std::size_t at) {
    skip_spaces(text, at);
    std::string_view rest = text.substr(at);
    while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ')) {
        rest.remove_suffix(1);
    }
    return std::string(rest);
}

} // namespace

std::optional<DriverLogEntry> parse_driver_log_line(std::string_view line) {
    std::size_t at = 0;
    std::optional<int> string;
    std::optional<int> number;
    // AMD and glslang: the severity first, then "0:12:".
    std::optional<bool> error = read_severity(line, at);
    if (error) {
        skip_spaces(line, at);
        string = read_number(line, at);
        if (!string || !skip(line, at, ":")) {
            return std::nullopt;
        }
        number = read_number(line, at);
        if (!number || !skip(line, at, ":")) {
            return std::nullopt;
        }
    } else {
        string = read_number(line, at);
        if (!string) {
            return std::nullopt;
        }
        if (skip(line, at, ":")) {
            // Mesa: 0:12(5): error: ...
            number = read_number(line, at);
            if (!number || !skip(line, at, "(") || !read_number(line, at) || !skip(line, at, ")")) {
                return std::nullopt;
            }
        } else if (skip(line, at, "(")) {
            // NVIDIA: 0(12) : error C1008: ...
            number = read_number(line, at);
            if (!number || !skip(line, at, ")")) {
                return std::nullopt;
            }
        } else {
            return std::nullopt;
        }
        skip_spaces(line, at);
        if (!skip(line, at, ":")) {
            return std::nullopt;
        }
        skip_spaces(line, at);
        error = read_severity(line, at);
        if (!error) {
            return std::nullopt;
        }
    }
    return DriverLogEntry{*string, *number, *error, rest_of(line, at)};
}

std::string map_driver_log(std::string_view log, int model_string, const CompileResult& model) {
    if (model.program == nullptr) {
        return "";
    }
    std::vector<Diagnostic> diagnostics;
    std::set<std::pair<std::size_t, std::string>> seen;
    std::size_t start = 0;
    while (start < log.size()) {
        std::size_t end = log.find('\n', start);
        if (end == std::string_view::npos) {
            end = log.size();
        }
        const std::optional<DriverLogEntry> entry =
            parse_driver_log_line(log.substr(start, end - start));
        start = end + 1;
        if (!entry || !entry->error || entry->source_string != model_string || entry->line < 1 ||
            static_cast<std::size_t>(entry->line) > model.glsl_line_offsets.size()) {
            continue;
        }
        const std::size_t offset =
            model.glsl_line_offsets[static_cast<std::size_t>(entry->line - 1)];
        if (offset == k_no_source_offset || offset > model.program->source.text.size() ||
            !seen.emplace(offset, entry->message).second) {
            continue;
        }
        diagnostics.push_back(
            {Severity::Error, offset,
             "the GL driver rejected the GLSL made from here: " + entry->message});
    }
    return format_diagnostics(model.program->source, diagnostics);
}

} // namespace hf::render
