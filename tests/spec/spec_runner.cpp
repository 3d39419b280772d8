// Runs every spec file of tests/spec (README.md there says what the expectation lines mean).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "tests/data_files.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

struct SpecFile {
    std::string path;
    std::string object;
    /// Every expected diagnostic in order: "error 4:1: message", "warning ...", "note ...".
    std::vector<std::string> expected_diagnostics;
    bool expects_error = false;
    struct Point {
        glm::dvec3 p;
        std::string value;
    };
    std::vector<Point> expected_values;
};

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) {
        text.pop_back();
    }
    return text;
}

SpecFile read_spec(const std::string& path) {
    SpecFile spec;
    spec.path = path;
    std::ifstream file(path);
    std::string line;
    const std::string value_marker = "-- expect value: ";
    const std::string object_marker = "-- object: ";
    while (std::getline(file, line)) {
        line = trimmed(line);
        bool diagnostic = false;
        for (const char* severity : {"error", "warning", "note"}) {
            const std::string marker = std::string("-- expect ") + severity + ": ";
            if (line.rfind(marker, 0) == 0) {
                spec.expected_diagnostics.push_back(severity + (" " + line.substr(marker.size())));
                spec.expects_error = spec.expects_error || marker == "-- expect error: ";
                diagnostic = true;
            }
        }
        if (diagnostic) {
            continue;
        }
        if (line.rfind(value_marker, 0) == 0) {
            std::istringstream fields(line.substr(value_marker.size()));
            SpecFile::Point point;
            std::string equals;
            fields >> point.p.x >> point.p.y >> point.p.z >> equals >> point.value;
            spec.expected_values.push_back(point);
        } else if (line.rfind(object_marker, 0) == 0) {
            spec.object = line.substr(object_marker.size());
        }
    }
    return spec;
}

std::vector<std::string> spec_files() {
    std::vector<std::string> files;
    for (const fs::path& file : test::data_files(HFSKETCH_SPEC_DIR, ".hf", true)) {
        files.push_back(file.string());
    }
    return files;
}

std::string test_name(const std::string& path) {
    std::string name = fs::relative(path, HFSKETCH_SPEC_DIR).replace_extension().string();
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
            c = '_';
        }
    }
    return name;
}

class Spec : public ::testing::TestWithParam<std::string> {};

TEST_P(Spec, BehavesAsWritten) {
    const SpecFile spec = read_spec(GetParam());
    ASSERT_TRUE(spec.expects_error || !spec.expected_values.empty())
        << GetParam() << " has no expectation line";
    std::string error;
    const auto source = read_source_file(GetParam(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.object = spec.object;
    const CompileResult result = compile(*source, options);

    std::string actual;
    for (const Diagnostic& d : result.diagnostics) {
        const LineColumn where = line_column(source->text, d.offset);
        const char* severity = d.severity == Severity::Error     ? "error "
                               : d.severity == Severity::Warning ? "warning "
                                                                 : "note ";
        actual += severity + std::to_string(where.line) + ":" + std::to_string(where.column) +
                  ": " + d.message + "\n";
    }
    std::string expected;
    for (const std::string& e : spec.expected_diagnostics) {
        expected += e + "\n";
    }
    EXPECT_EQ(actual, expected) << GetParam() << "\n" << format_diagnostics(*source, result.diagnostics);
    if (spec.expects_error) {
        EXPECT_FALSE(result.ok);
        return;
    }
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, result.info.params.value_or(std::vector<double>{}));
    for (const SpecFile::Point& point : spec.expected_values) {
        const double value = evaluator.value(point.p);
        if (point.value == "error") {
            EXPECT_TRUE(std::isnan(value)) << "at " << point.p.x << " " << point.p.y << " "
                                           << point.p.z << ": got " << value;
        } else if (point.value == "inf" || point.value == "-inf") {
            EXPECT_EQ(value, point.value == "inf" ? INFINITY : -INFINITY)
                << "at " << point.p.x << " " << point.p.y << " " << point.p.z;
        } else {
            const double want = std::stod(point.value);
            EXPECT_NEAR(value, want, 1e-6 * std::max(1.0, std::abs(want)))
                << "at " << point.p.x << " " << point.p.y << " " << point.p.z;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Files, Spec, ::testing::ValuesIn(spec_files()),
                         [](const auto& test_info) { return test_name(test_info.param); });

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Spec);

TEST(SpecSuite, HasAtLeastFortyErrorCases) {
    test::expect_data_folder(HFSKETCH_SPEC_DIR, ".hf", "the spec files", true);
    int errors = 0;
    for (const std::string& path : spec_files()) {
        errors += read_spec(path).expects_error ? 1 : 0;
    }
    EXPECT_GE(errors, 40);
}

} // namespace
} // namespace hf
