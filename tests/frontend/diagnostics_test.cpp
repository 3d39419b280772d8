#include <gtest/gtest.h>

#include "hf2glsl/diagnostics.hpp"

namespace hf {
namespace {

TEST(Diagnostics, LineAndColumnFromOffset) {
    const std::string text = "ab\ncd\r\nef";
    EXPECT_EQ(line_column(text, 0).line, 1);
    EXPECT_EQ(line_column(text, 4).line, 2);
    EXPECT_EQ(line_column(text, 4).column, 2);
    EXPECT_EQ(line_column(text, 7).line, 3);
    EXPECT_EQ(line_column(text, 7).column, 1);
}

TEST(Diagnostics, FormatHasSourceLineAndCaret) {
    const SourceFile file{"m.hf", "m(x[3], a[1])\r\n{\r\n  m = hfFoo(x);\r\n}\r\n"};
    const Diagnostic d{Severity::Error, file.text.find("hfFoo"), "unknown function 'hffoo'"};
    EXPECT_EQ(format_diagnostic(file, d), "m.hf:3:7: error: unknown function 'hffoo'\n"
                                          "    m = hfFoo(x);\n"
                                          "        ^\n");
}

TEST(Diagnostics, SinkStopsStoringAfterTheLimit) {
    DiagnosticSink sink;
    for (int i = 0; i < 1000; ++i) {
        sink.error(0, "e");
    }
    EXPECT_EQ(sink.error_count(), 1000);
    EXPECT_EQ(static_cast<int>(sink.diagnostics().size()), DiagnosticSink::k_max_errors);
    EXPECT_EQ(sink.dropped_errors(), 1000 - DiagnosticSink::k_max_errors);
}

} // namespace
} // namespace hf
