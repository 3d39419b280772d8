// Reading a GL driver's shader info log back to the model: the log line forms of the drivers
// (one line per case), and the mapping through CompileResult::glsl_line_offsets.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/glsl_emitter.hpp"
#include "host/render/driver_log.hpp"

namespace hf::render {
namespace {

struct LogLineCase {
    const char* line;
    bool parsed;
    int source_string;
    int line_number;
    bool error;
    const char* message;
};

class DriverLogLine : public ::testing::TestWithParam<LogLineCase> {};

TEST_P(DriverLogLine, IsRead) {
    const LogLineCase& c = GetParam();
    const std::optional<DriverLogEntry> entry = parse_driver_log_line(c.line);
    ASSERT_EQ(entry.has_value(), c.parsed) << c.line;
    if (!entry) {
        return;
    }
    EXPECT_EQ(entry->source_string, c.source_string);
    EXPECT_EQ(entry->line, c.line_number);
    EXPECT_EQ(entry->error, c.error);
    EXPECT_EQ(entry->message, c.message);
}

INSTANTIATE_TEST_SUITE_P(
    DriverLog, DriverLogLine,
    ::testing::Values(LogLineCase{"0:12(5): error: no function with name 'f'", true, 0, 12, true,
                                  "no function with name 'f'"},
                      LogLineCase{"3:7(20): warning: unused variable\r", true, 3, 7, false,
                                  "unused variable"},
                      LogLineCase{"0(12) : error C1008: undefined variable \"v\"", true, 0, 12,
                                  true, "undefined variable \"v\""},
                      LogLineCase{"ERROR: 0:44: 'v' : undeclared identifier", true, 0, 44, true,
                                  "'v' : undeclared identifier"},
                      LogLineCase{"WARNING: 2:1: extension not supported", true, 2, 1, false,
                                  "extension not supported"},
                      LogLineCase{"error: linking failed", false, 0, 0, false, ""},
                      LogLineCase{"0:12: error: no column", false, 0, 0, false, ""},
                      LogLineCase{"12345678901:1(1): error: too long", false, 0, 0, false, ""},
                      LogLineCase{"", false, 0, 0, false, ""}));

CompileResult compile_model(const std::string& text) {
    return compile(SourceFile{"m.hf", text}, CompileOptions{});
}

/// The 1-based line of `glsl` that contains `needle` (0 when none).
// The first line holding `needle` at or after the first `after`.
int glsl_line_of(const std::string& glsl, const std::string& needle,
                 const std::string& after = "") {
    const std::size_t at = glsl.find(needle, glsl.find(after));
    if (at == std::string::npos) {
        return 0;
    }
    return 1 +
           static_cast<int>(std::count(glsl.begin(), glsl.begin() + static_cast<long>(at), '\n'));
}

TEST(DriverLog, ErrorsAboutModelLinesBecomeDiagnostics) {
    const CompileResult model = compile_model("m(x[3], a[1]) {\n"
                                              "  r = 2;\n"
                                              "  m = r - x[1];\n"
                                              "}\n");
    ASSERT_TRUE(model.ok);
    const int r_line = glsl_line_of(model.glsl, "v_r = 2.0;");
    const int m_line = glsl_line_of(model.glsl, "return (v_r - hf_x[0]);");
    ASSERT_GT(r_line, 0) << model.glsl;
    ASSERT_GT(m_line, 0) << model.glsl;
    const std::string r = std::to_string(r_line);
    const std::string log = "0:" + r + "(3): error: first\n" + // the statement r = 2
                            "0:" + r + "(9): error: first\n" + // repeated: dropped
                            "0:" + std::to_string(m_line) + "(5): warning: a warning\n" +
                            "0:1(1): error: in the header comment\n" + // not from the model
                            "1:" + r + "(1): error: another source string\n" +
                            "0:99999(1): error: past the end\n" +
                            "ERROR: 0:" + std::to_string(m_line) + ": second\n";
    EXPECT_EQ(map_driver_log(log, 0, model),
              "m.hf:2:3: error: the GL driver rejected the GLSL made from here: first\n"
              "    r = 2;\n"
              "    ^\n"
              "m.hf:3:3: error: the GL driver rejected the GLSL made from here: second\n"
              "    m = r - x[1];\n"
              "    ^\n");
    EXPECT_EQ(map_driver_log("error: linking failed\n", 0, model), "");
}

TEST(DriverLog, EveryGlslLineHasAnOffset) {
    const std::string text = "m(x[3], a[1]) {\n"
                             "  i = 0;\n"
                             "  while i < 3 loop\n"
                             "    if i > 1 then i = i + 2; else i = i + 1; endif;\n"
                             "  endloop;\n"
                             "  m = i;\n"
                             "}\n";
    const CompileResult model = compile_model(text);
    ASSERT_TRUE(model.ok);
    ASSERT_EQ(model.glsl_line_offsets.size(),
              static_cast<std::size_t>(std::count(model.glsl.begin(), model.glsl.end(), '\n')));
    // A statement's lines map to it, the closing lines of if and while to the if and the while.
    // In the point form of m (the library's interval forms have lines like these too).
    const auto offset_of_line = [&](const std::string& needle,
                                    const std::string& after = "float hf_o_m(") {
        const int line = glsl_line_of(model.glsl, needle, after);
        return line > 0 ? model.glsl_line_offsets[static_cast<std::size_t>(line - 1)]
                        : std::size_t{0};
    };
    EXPECT_EQ(offset_of_line("v_i = (v_i + 2.0);"), text.find("i = i + 2"));
    EXPECT_EQ(offset_of_line("} else {"), text.find("if i > 1"));
    EXPECT_EQ(offset_of_line("if (hf_loop_budget <= 0)"), text.find("while"));
    EXPECT_EQ(offset_of_line("return v_i;"), text.find("m = i"));
    EXPECT_EQ(offset_of_line("float hf_model(vec3 p)"), 0u);
    EXPECT_EQ(offset_of_line("float hf_nan()", ""), k_no_source_offset);
}

} // namespace
} // namespace hf::render
