// The object's attributes (Evaluator::attributes, docs/semantics-attributes.md): the coloured toy
// of tests/attributes/ against the reference interpreter's s[1..3] (and f) at its 200 points.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

const fs::path k_attributes = HFSKETCH_ATTRIBUTES_DIR;

CompileResult compile_text(const std::string& text) {
    CompileOptions options;
    options.emit_glsl = false;
    return compile(SourceFile{"attributes.hf", text}, options);
}

/// The tolerance of the geometry's reference tests (reference_models_test.cpp).
double reference_tolerance(double expected) { return 1e-4 * std::max(1.0, std::abs(expected)); }

TEST(EvaluatorAttributes, ColouredToyMatchesTheReference) {
    std::string error;
    const auto source = read_source_file((k_attributes / "coloured_toy.hf").string(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(*source, options);
    ASSERT_TRUE(result.ok) << format_diagnostics(*source, result.diagnostics);
    Evaluator evaluator(result.program, {});
    std::ifstream points(k_attributes / "coloured_toy.pts");
    std::ifstream values(k_attributes / "coloured_toy.ref");
    std::ifstream attributes(k_attributes / "coloured_toy.sref");
    ASSERT_TRUE(points && values && attributes) << "cannot read " << k_attributes.string();
    std::string point_line;
    int compared = 0;
    int matched = 0;
    double largest = 0.0;
    while (std::getline(points, point_line)) {
        std::istringstream fields(point_line);
        glm::dvec3 p;
        fields >> p.x >> p.y >> p.z;
        double f = 0.0;
        double want[3];
        ASSERT_TRUE(values >> f && attributes >> want[0] >> want[1] >> want[2]) << point_line;
        const double value = evaluator.value(p);
        EXPECT_NEAR(value, f, reference_tolerance(f)) << "f at " << point_line;
        const std::span<const double> s = evaluator.attributes();
        ASSERT_EQ(s.size(), 3u);
        bool point_ok = true;
        for (int k = 0; k < 3; ++k) {
            const double d = std::abs(s[static_cast<std::size_t>(k)] - want[k]);
            largest = std::max(largest, d);
            point_ok = point_ok && d <= reference_tolerance(want[k]);
            EXPECT_NEAR(s[static_cast<std::size_t>(k)], want[k], reference_tolerance(want[k]))
                << "s[" << k + 1 << "] at " << point_line;
        }
        matched += point_ok ? 1 : 0;
        ++compared;
    }
    EXPECT_EQ(compared, 200);
    EXPECT_EQ(matched, compared);
    std::cout << "coloured_toy: " << matched << " / " << compared
              << " points match, largest difference " << largest << "\n";
}

TEST(EvaluatorAttributes, EmptyWithoutS) {
    const CompileResult result = compile_text("m(x[3], a[1]) {\n    m = 1 - x[1];\n}\n");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    evaluator.value({0.0, 0.0, 0.0});
    EXPECT_TRUE(evaluator.attributes().empty());
}

/// s starts at 0 at every point: a colour set at one point is gone at the next, where the call
/// does not write.
TEST(EvaluatorAttributes, ZeroedBeforeEachPoint) {
    const CompileResult result = compile_text("m(x[3], a[1], s[4]) {\n"
                                              "    d = hfA_SetColor(x[1], s, 0.25, 0.5, 0.75);\n"
                                              "    m = 1 - x[1] * x[1];\n"
                                              "}\n");
    ASSERT_TRUE(result.ok);
    Evaluator evaluator(result.program, {});
    EXPECT_DOUBLE_EQ(evaluator.value({0.5, 0.0, 0.0}), 0.75);
    EXPECT_EQ(std::vector<double>(evaluator.attributes().begin(), evaluator.attributes().end()),
              (std::vector<double>{0.25, 0.5, 0.75, 0.0}));
    evaluator.value({-0.5, 0.0, 0.0});
    EXPECT_EQ(std::vector<double>(evaluator.attributes().begin(), evaluator.attributes().end()),
              (std::vector<double>{0.0, 0.0, 0.0, 0.0}));
}

/// A called object gets a copy of the s passed to it (docs/language.md): what it writes stays
/// in its copy.
TEST(EvaluatorAttributes, CalleesWriteTheirOwnCopy) {
    const CompileResult result = compile_text("part(x[3], a[1], s[3]) {\n"
                                              "    d = hfA_SetColor(1, s, 1, 1, 1);\n"
                                              "    part = 1;\n"
                                              "}\n"
                                              "my_model(x[3], a[1], s[3]) {\n"
                                              "    my_model = part(x, a, s);\n"
                                              "}\n");
    ASSERT_TRUE(result.ok) << (result.diagnostics.empty() ? "" : result.diagnostics[0].message);
    Evaluator evaluator(result.program, {});
    EXPECT_DOUBLE_EQ(evaluator.value({0.0, 0.0, 0.0}), 1.0);
    EXPECT_EQ(std::vector<double>(evaluator.attributes().begin(), evaluator.attributes().end()),
              (std::vector<double>{0.0, 0.0, 0.0}));
}

} // namespace
} // namespace hf
