#pragma once
// Diagnostics: messages with a byte offset into a source file. Line and column are computed
// only when a diagnostic is printed.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hf {

/// A model's text and the name it is reported under.
struct SourceFile {
    std::string name;
    std::string text;
};

/// 1-based line and column of a byte offset (columns count bytes).
struct LineColumn {
    int line = 1;
    int column = 1;
};

/// Line and column of `offset` in `text`; "\r\n" counts as one line end. The end of a text
/// that ends in a line end is the end of its last line (a place in the file, not a line past it).
LineColumn line_column(std::string_view text, std::size_t offset);

enum class Severity { Error, Warning, Note };

/// One message about a place in the source.
struct Diagnostic {
    Severity severity = Severity::Error;
    std::size_t offset = 0;
    std::string message;
};

/// Collects diagnostics in the order they were reported. After `k_max_errors` errors it keeps
/// counting but stores no more (a garbage file must not produce millions of lines).
class DiagnosticSink {
  public:
    static constexpr int k_max_errors = 50;

    void error(std::size_t offset, std::string message);
    void warning(std::size_t offset, std::string message);
    /// A note on the error reported just before (where something it is about began); dropped
    /// with that error past the limit.
    void note(std::size_t offset, std::string message);
    bool has_errors() const { return error_count_ > 0; }
    int error_count() const { return error_count_; }
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
    /// Errors counted but not stored.
    int dropped_errors() const { return dropped_; }

  private:
    std::vector<Diagnostic> diagnostics_;
    int error_count_ = 0;
    int dropped_ = 0;
};

/// "file:line:col: error: message", then the source line and a caret under the column.
std::string format_diagnostic(const SourceFile& file, const Diagnostic& diagnostic);

/// Every diagnostic formatted, each ending in a newline.
std::string format_diagnostics(const SourceFile& file, const std::vector<Diagnostic>& all);

} // namespace hf
