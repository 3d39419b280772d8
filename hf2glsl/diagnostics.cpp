#include "hf2glsl/diagnostics.hpp"

#include <algorithm>

namespace hf {

namespace {

// `offset` within `text`, and the end of the text before its final line end.
std::size_t reported_offset(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    if (offset == text.size() && offset > 0 && text[offset - 1] == '\n') {
        --offset;
        if (offset > 0 && text[offset - 1] == '\r') {
            --offset;
        }
    }
    return offset;
}

} // namespace

LineColumn line_column(std::string_view text, std::size_t offset) {
    offset = reported_offset(text, offset);
    LineColumn where;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++where.line;
            line_start = i + 1;
        }
    }
    where.column = static_cast<int>(offset - line_start) + 1;
    return where;
}

void DiagnosticSink::error(std::size_t offset, std::string message) {
    ++error_count_;
    if (error_count_ > k_max_errors) {
        ++dropped_;
        return;
    }
    diagnostics_.push_back({Severity::Error, offset, std::move(message)});
}

void DiagnosticSink::warning(std::size_t offset, std::string message) {
    diagnostics_.push_back({Severity::Warning, offset, std::move(message)});
}

void DiagnosticSink::note(std::size_t offset, std::string message) {
    if (error_count_ <= k_max_errors) {
        diagnostics_.push_back({Severity::Note, offset, std::move(message)});
    }
}

namespace {

std::string_view severity_word(Severity severity) {
    switch (severity) {
    case Severity::Error:
        return "error";
    case Severity::Warning:
        return "warning";
    case Severity::Note:
        return "note";
    }
    return "error";
}

// The source line around `offset`, without its line end ("\n" or "\r\n").
std::string_view source_line(std::string_view text, std::size_t offset) {
    offset = reported_offset(text, offset);
    std::size_t begin = offset;
    while (begin > 0 && text[begin - 1] != '\n') {
        --begin;
    }
    std::size_t end = text.find('\n', offset);
    if (end == std::string_view::npos) {
        end = text.size();
    }
    if (end > begin && text[end - 1] == '\r') {
        --end;
    }
    return text.substr(begin, end - begin);
}

} // namespace

std::string format_diagnostic(const SourceFile& file, const Diagnostic& diagnostic) {
    const LineColumn where = line_column(file.text, diagnostic.offset);
    std::string out = file.name + ":" + std::to_string(where.line) + ":" +
                      std::to_string(where.column) + ": " +
                      std::string(severity_word(diagnostic.severity)) + ": " + diagnostic.message +
                      "\n";
    const std::string_view line = source_line(file.text, diagnostic.offset);
    std::string caret;
    for (int i = 0; i + 1 < where.column && i < static_cast<int>(line.size()); ++i) {
        caret += line[static_cast<std::size_t>(i)] == '\t' ? '\t' : ' ';
    }
    out += "  " + std::string(line) + "\n  " + caret + "^\n";
    return out;
}

std::string format_diagnostics(const SourceFile& file, const std::vector<Diagnostic>& all) {
    std::string out;
    for (const Diagnostic& diagnostic : all) {
        out += format_diagnostic(file, diagnostic);
    }
    return out;
}

} // namespace hf
