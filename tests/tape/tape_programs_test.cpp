// Small programs lowered to tapes: branches, loops, run-time errors and the reasons a program
// has no tape, each against the tree evaluator.

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "tests/tape/tape_compare.hpp"

namespace hf {
namespace {

// A one-object program's body, points it must agree at (besides a fixed set in [-2, 2]^3),
// the reason it has no tape ("": it has one), what it shows.
struct ProgramCase {
    const char* body;
    std::vector<glm::dvec3> points;
    const char* reason;
    const char* shows;
};

std::shared_ptr<const CheckedProgram> checked(const std::string& text) {
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(SourceFile{"test.hf", text}, options);
    EXPECT_TRUE(result.ok) << format_diagnostics(SourceFile{"test.hf", text}, result.diagnostics);
    return result.program;
}

std::string program_text(const char* body) {
    const std::string text = body;
    return text.find('{') != std::string::npos ? text : "my_model(x[3], a[1]) {\n" + text + "\n}\n";
}

std::vector<glm::dvec3> grid_points() {
    std::vector<glm::dvec3> points;
    for (int i = 0; i < 64; ++i) {
        points.push_back({-2.0 + (i % 4) * 4.0 / 3.0, -2.0 + (i / 4 % 4) * 4.0 / 3.0,
                          -2.0 + (i / 16) * 4.0 / 3.0});
    }
    return points;
}

class TapeProgram : public ::testing::TestWithParam<ProgramCase> {};

TEST_P(TapeProgram, MatchesTheEvaluator) {
    const ProgramCase& c = GetParam();
    const auto program = checked(program_text(c.body));
    ASSERT_TRUE(program);
    const tape::LowerResult lowered = tape::lower(*program, {});
    if (*c.reason != '\0') {
        EXPECT_FALSE(lowered.tape) << c.shows;
        EXPECT_EQ(lowered.reason, c.reason) << c.shows;
        return;
    }
    ASSERT_TRUE(lowered.tape) << c.shows << ": " << lowered.reason;
    Evaluator evaluator(program, {});
    tape::PointEvaluator points(*lowered.tape);
    std::vector<glm::dvec3> at = c.points;
    const auto grid = grid_points();
    at.insert(at.end(), grid.begin(), grid.end());
    test::TapeComparison result;
    test::compare_tape(evaluator, points, at, result);
    EXPECT_EQ(result.mismatches, 0) << c.shows << ": " << result.first_mismatch << "\n"
                                    << tape::dump(*lowered.tape);
    EXPECT_EQ(result.not_bit_equal, 0) << c.shows;
}

INSTANTIATE_TEST_SUITE_P(
    Lowering, TapeProgram,
    ::testing::Values(
        ProgramCase{"if x[1] > 0 then v = x[2]; else v = -x[3]; endif; my_model = v;",
                    {{1, 2, 3}, {-1, 2, 3}, {0, 2, 3}},
                    "",
                    "a point-dependent if becomes a select"},
        ProgramCase{"if x[1] > 0 then if x[2] > 0 then v = 1; else v = 2; endif;\n"
                    "else v = 3; endif; my_model = v;",
                    {{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}},
                    "",
                    "nested ifs"},
        ProgramCase{"if x[1] > 0 then t = 1; endif; my_model = t;",
                    {{1, 0, 0}, {-1, 0, 0}},
                    "",
                    "a variable assigned on one branch only fails where it is read unassigned"},
        ProgramCase{"if x[1] > 0 then v = sqrt(x[1]); else v = 0; endif; my_model = v;",
                    {{-1, 0, 0}, {4, 0, 0}},
                    "",
                    "sqrt of a negative inside the untaken branch does not fail"},
        ProgramCase{"if x[1] > 0 then if x[2] > 0 then v = 1 / x[3]; else v = 1; endif;\n"
                    "else v = 2; endif; my_model = v;",
                    {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {1, 1, 2}},
                    "",
                    "an error in a nested branch counts under both conditions"},
        ProgramCase{"array v[2]; v[1] = 1; if x[1] > 0 then v[2] = x[2]; endif;\n"
                    "my_model = v[1] + v[2];",
                    {{1, 5, 0}, {-1, 5, 0}},
                    "",
                    "an element assigned on one branch only"},
        ProgramCase{"if x[1] > 0 then i = 0; while i < 3 loop i = i + 1; endloop; v = i;\n"
                    "else v = x[2]; endif; my_model = v;",
                    {{1, 7, 0}, {-1, 7, 0}},
                    "",
                    "a constant loop inside a point-dependent branch"},
        ProgramCase{"i = 0; acc = 0; while i < 10 loop acc = acc + x[1] * i; i = i + 1; endloop;\n"
                    "my_model = acc;",
                    {{1.5, 0, 0}},
                    "",
                    "a constant loop unrolls"},
        ProgramCase{"i = 0; while i < 65000 loop i = i + 1; endloop; my_model = i + x[1];",
                    {{1, 0, 0}},
                    "",
                    "65000 iterations are within the budget"},
        ProgramCase{"i = 0; while 1 loop i = i + 1; endloop; my_model = x[1];",
                    {{1, 0, 0}},
                    "",
                    "past the loop budget the tape always fails"},
        ProgramCase{"if x[1] > 0 then i = 0; while 1 loop i = i + 1; endloop; endif;\n"
                    "my_model = x[1];",
                    {{1, 0, 0}, {-1, 0, 0}},
                    "",
                    "past the loop budget on one branch fails there only"},
        ProgramCase{"if x[1] > 0 then i = 0; while i < 64999 loop i = i + 1; endloop; endif;\n"
                    "j = 0; while j < 2 loop j = j + 1; endloop; my_model = x[1];",
                    {{1, 0, 0}, {-1, 0, 0}},
                    "",
                    "a loop after branches that spent the budget differently fails on the path "
                    "that spent more"},
        ProgramCase{"my_model = x[1] + 1 / 0;",
                    {{1, 0, 0}},
                    "",
                    "a constant division by zero always fails"},
        ProgramCase{"array v[3]; v = [1, 2, 3]; i = 4; my_model = v[i] + x[1];",
                    {{1, 0, 0}},
                    "",
                    "a constant index out of range always fails"},
        ProgramCase{"array box[6]; array w[2]; box = [-1, -1, -1, 1, 1, 1]; w = [1, 2];\n"
                    "my_model = hfBezierVolume(x, 2, 2, 2, box, w);",
                    {{0, 0, 0}},
                    "",
                    "a library function's constant error always fails"},
        ProgramCase{"array c[3]; array u[3]; c = [0, 0, 0]; u = [0, 0, 0];\n"
                    "my_model = hfDCylinder(x, c, u, 1);",
                    {{0, 0, 0}},
                    "",
                    "hfDCylinder with a zero axis always fails"},
        ProgramCase{"array t[9]; array w[1]; t = [0, 0, 0, 1, 0, 0, 2, 0, 0]; w = [1];\n"
                    "my_model = hfConvTriangle(x, t, w, 0.1) + x[1];",
                    {{0, 0, 0}},
                    "",
                    "a triangle without area always fails"},
        ProgramCase{"array v[9]; array t[3]; array w[1]; v = [0, 0, 0, 1, 0, 0, 0, 1, 0];\n"
                    "t = [1, 2, 4]; w = [1]; my_model = hfConvMesh(x, v, t, w, 0.1) + x[1];",
                    {{0, 0, 0}},
                    "",
                    "a mesh index out of range always fails"},
        ProgramCase{"array v[9]; array t[3]; array w[1]; v = [0, 0, 0, 1, 0, 0, 0, 1, 0];\n"
                    "t = [1, 2, 3]; t[3] = x[1]; w = [1]; my_model = hfConvMesh(x, v, t, w, 0.1);",
                    {},
                    "hfConvMesh with vertex indices that depend on the point has no tape form yet "
                    "(line 3)",
                    "a point-dependent mesh index has no tape"},
        ProgramCase{"my_model = hfDUni(x[1], x[2], x[3], 0.3);",
                    {},
                    "hfDUni with r or alpha that depend on the point has no tape form yet (line 2)",
                    "a point-dependent SARDEF radius has no tape"},
        ProgramCase{"array hsv[3]; array rgb[3]; hsv = [200, 0.5, 0.8]; rgb = [0, 0, 0];\n"
                    "d = hfA_HSVToRGB(hsv, rgb); my_model = x[1] * rgb[1] + rgb[2] - rgb[3];",
                    {{1, 0, 0}},
                    "",
                    "a call on constants folds, with or without a tape form"},
        ProgramCase{"t = sqrt(x[1]); my_model = 1;",
                    {{-1, 0, 0}, {1, 0, 0}},
                    "",
                    "an unused instruction that can fail is kept"},
        ProgramCase{"my_model = hfTaperX(x, 0, 0, 1, 2) + x[2];",
                    {{0, 1, 1}, {1, 1, 1}},
                    "",
                    "a division inside an expansion fails under its own condition"},
        ProgramCase{"array p[3]; array c[3]; c = [0, 0, 0]; p[1] = x[1]; p[2] = x[2];\n"
                    "p[3] = x[3]; if x[1] > 0 then d = hfShift3D(p, 1, 0, 0); endif;\n"
                    "my_model = hfSphere(p, c, 1);",
                    {{1, 0, 0}, {-0.5, 0, 0}},
                    "",
                    "a transformation on one branch"},
        ProgramCase{"inner(x[3], a[1]) { d = hfShift3D(x, 1, 0, 0); inner = x[1]; }\n"
                    "my_model(x[3], a[1]) { v = inner(x, a); my_model = x[1] + v; }\n",
                    {{1, 0, 0}},
                    "",
                    "objects receive copies"},
        ProgramCase{"i = 0; while i < x[1] loop i = i + 1; endloop; my_model = i;",
                    {},
                    "a while loop whose condition depends on the point (line 2)",
                    "a point-dependent while has no tape"},
        ProgramCase{"array v[3]; v = [1, 2, 3]; my_model = v[x[1]];",
                    {},
                    "an array index that depends on the point (line 2)",
                    "a point-dependent index has no tape"},
        ProgramCase{"my_model = hfA_NoiseP(x);",
                    {},
                    "hfA_NoiseP has no tape form yet (line 2)",
                    "a library function without a tape form"}),
    [](const auto& test_info) { return "case_" + std::to_string(test_info.index); });

TEST(TapeLowering, SharesCommonSubexpressionsAndDropsDeadCode) {
    const auto program = checked("my_model(x[3], a[1]) { t = x[3] * 2;\n"
                                 "my_model = (x[1] * x[2]) + (x[1] * x[2]); }");
    const tape::LowerResult lowered = tape::lower(*program, {});
    ASSERT_TRUE(lowered.tape) << lowered.reason;
    EXPECT_EQ(tape::dump(*lowered.tape), "r0 = x\n"
                                         "r1 = y\n"
                                         "r2 = mul r0 r1\n"
                                         "r3 = add r2 r2\n"
                                         "field r3\n");
}

TEST(TapeLowering, DumpsTheIntervalHints) {
    const auto program = checked("my_model(x[3], a[1]) { array c[3]; c = [1, 2, 3];\n"
                                 "my_model = hfSphere(x, c, 0.5); }");
    const tape::LowerResult lowered = tape::lower(*program, {});
    ASSERT_TRUE(lowered.tape) << lowered.reason;
    ASSERT_EQ(lowered.tape->hints.size(), 1u);
    // x's registers, wherever the lowering put them.
    std::string x;
    for (const tape::Op axis : {tape::Op::X, tape::Op::Y, tape::Op::Z}) {
        for (std::size_t i = 0; i < lowered.tape->instructions.size(); ++i) {
            if (lowered.tape->instructions[i].op == axis) {
                x += (x.empty() ? "r" : " r") + std::to_string(i);
            }
        }
    }
    const std::string dump = tape::dump(*lowered.tape);
    const std::string hint =
        "hint r" + std::to_string(lowered.tape->field) + " = hfSphere([" + x + "], [1 2 3], 0.5)\n";
    EXPECT_NE(dump.find(hint), std::string::npos) << dump;
}

TEST(TapeLowering, ParametersAreConstants) {
    const auto program = checked("my_model(x[3], a[2]) { my_model = a[1] * x[1] + a[2] * a[2]; }");
    const std::vector<double> params{2.0, 3.0};
    const tape::LowerResult lowered = tape::lower(*program, params);
    ASSERT_TRUE(lowered.tape) << lowered.reason;
    EXPECT_EQ(tape::dump(*lowered.tape), "r0 = x\n"
                                         "r1 = const 2\n"
                                         "r2 = const 9\n"
                                         "r3 = mul r0 r1\n"
                                         "r4 = add r2 r3\n"
                                         "field r4\n");
}

} // namespace
} // namespace hf
