// Every library function with a tape form, called with point-dependent and degenerate
// arguments, against the tree evaluator (bit-equal except where the expansion says otherwise).

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/expand.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "tests/tape/tape_compare.hpp"

namespace hf {
namespace {

// A body of my_model(x[3], a[1], s[3]) with these arrays and q, a copy of x; whether its values
// may differ from the evaluator's in the last bits (hfSuperell's pow).
struct ExpansionCase {
    const char* body;
    bool exact = true;
    /// The lowering gives no tape (an argument it needs constant depends on the point).
    bool no_tape = false;
};

const char* const k_prelude =
    "array c[3]; array q[3]; array x0[2]; array y0[2]; array z0[2]; array w1[2]; array w2[2];\n"
    "array v[6]; array e[6]; array curve[9]; array col[3]; array col2[3]; array box[6];\n"
    "array bw[12]; array bnd[6]; array tri[18]; array faces[6]; array r2[2]; array th[2];\n"
    "array k2[6]; array an[2]; array keys[3]; array k5[7]; array blk[3];\n"
    "c = [0.5, -0.25, 0.1]; x0 = [0, 1]; y0 = [0, 0.5]; z0 = [0, -0.5]; w1 = [1, 2];\n"
    "w2 = [1.5, 0]; v = [0, 0, 0, 1, 0, 0]; e = [1, 0, 0, 1, 1, 0];\n"
    "curve = [0, 0, 0, 1, 0, 0, 1, 1, 0]; col = [0.1, 0.2, 0.3]; col2 = [1, 0.5, 0];\n"
    "bnd = [1, 1.5, 2, 0.5, 1, 1]; q[1] = x[1]; q[2] = x[2]; q[3] = x[3];\n";

const ExpansionCase k_cases[] = {
    {"my_model = hfSphere(x, c, 1.5);"},
    {"my_model = hfEllipsoid(x, c, 1, 2, 0.5);"},
    {"my_model = hfEllipsoid(x, c, 0, 2, 0.5);"},
    {"my_model = hfEllipsoid(x, c, x[1], 2, 0.5);"},
    {"my_model = hfCylinderX(x, c, 1) + hfCylinderY(x, c, 1.5) + hfCylinderZ(x, c, 0.5);"},
    {"my_model = hfEllCylX(x, c, 1, 2) + hfEllCylY(x, c, 1, 0) + hfEllCylZ(x, c, x[1], 1);"},
    {"my_model = hfConeX(x, c, 0.5) + hfConeY(x, c, 1) + hfConeZ(x, c, 2);"},
    {"my_model = hfConeX(x, c, x[2]);"},
    {"my_model = hfEllConeX(x, c, 0.5, 2) + hfEllConeY(x, c, 1, 1) + hfEllConeZ(x, c, 2, 3);"},
    {"my_model = hfTorusX(x, c, 1.5, 0.5) + hfTorusY(x, c, 1, 0.2) + hfTorusZ(x, c, 2, 1);"},
    {"my_model = hfBlock(x, c, 1, 2, 3) + hfBlock(x, c, -1, 2, 3) + hfBlock(x, c, x[1], 1, 1);"},
    {"my_model = hfSuperell(x, c, 1, 2, 1.5, 0.5, 2);", false},
    {"my_model = hfSuperell(x, c, 1, 2, 1.5, 1, 1) + hfSuperell(x, c, x[1], 1, 1, 2, 2);", false},
    {"my_model = hfSuperell(x, c, 1, 1, 1, 0, 1);"},
    {"my_model = hfBlobby(x, x0, y0, z0, w1, w2, 0.3);"},
    {"my_model = hfMetaball(x, x0, y0, z0, w1, w2, 0.3);"},
    {"my_model = hfSoft(x, x0, y0, z0, w1, 0.3);"},
    {"my_model = hfNoiseG(x, 0.45, 1.7, 0.8) + hfNoiseG(x, x[1], 3, 1.5);"},
    {"box = [-1, -1.5, -1, 1, 1.5, 2]; bw = [1, 2, 3, -1, 0.5, 0, 2, 1, -2, 1, 0.25, 3];\n"
     "my_model = hfBezierVolume(x, 2, 3, 2, box, bw) + hfBezierVolume(x, 1, 1, 1, box, bw);"},
    {"box = [-1, -1.5, -1, 1, 1.5, 2]; bw = [1, 2, 3, 4, 5, 6, 7, 8, 9, 1, 2, 3];\n"
     "my_model = hfBezierVolume(x, 2.7, 0.5, 3, box, bw);"},
    {"d = hfScale3D(q, 2, 0.5, 1); my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfScale3D(q, x[1], 0.5, 1); my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfShift3D(q, 1, 2, 3); my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfRotate3DX(q, 0.7); d = hfRotate3DY(q, x[1]); d = hfRotate3DZ(q, -2);\n"
     "my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfTwistX(q, -1, 1, 0, 1.5); d = hfTwistY(q, 0, 2, 1, 0); d = hfTwistZ(q, 1, 2, 0, 1);\n"
     "my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfTaperX(q, -1, 1, 0.5, 1.5); d = hfTaperY(q, 0, 2, 0, 1);\n"
     "d = hfTaperZ(q, 2 / 3, 2 / 3, 1, 2); my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfStretch3D(q, c, 2, 0.5, 1.5); my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfSpaceMapCubic(q, v, e, bnd); my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"d = hfSpaceMapExp(q, v, e, bnd); my_model = hfEllipsoid(q, c, 1, 2, 0.5);"},
    {"my_model = hfBlendUni(hfSphere(x, c, 1), x[1] - 0.2, 0.5, 1, 2) +\n"
     "hfBlendInt(hfSphere(x, c, 1), x[2], 0.5, 1, x[3]);"},
    {"my_model = hfConvPoint(x, v, w1, 0.5);"},
    {"my_model = hfConvLine(x, v, e, w1, 0.5);"},
    {"my_model = hfConvCurve(x, curve, w1, 0.5);"},
    {"my_model = hfConvLineR(x, v, e, 0.5) + hfConvLineR(x, v, e, 2);"},
    {"my_model = hfSawtooth(x[1], 5, 2, 0.5) + hfSawtooth(x[2], 1, 2, 0.5);"},
    {"f = hfSphere(x, c, 1.5); d = hfA_SetColor(f, s, 1, 0.5, 0); my_model = f;"},
    {"f = hfSphere(x, c, 1.5); d = hfA_SetAttributes(f, s, col); my_model = f;"},
    {"d = hfA_Lerp(s, col, col2, x[1], -1, 1); my_model = x[2] + d;"},
    {"d = hfA_Cerp(s, col, col2, x[1], -1, 1); my_model = x[2] + d;"},
    {"my_model = hfA_Clamp(x[1], -0.5, 0.5) + hfA_Pulse(x[2], -0.5, 0.5) + hfA_Step(x[3], 0.3);"},
    {"tri = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 2, 0, 1];\n"
     "my_model = hfConvTriangle(x, tri, w1, 0.5);"},
    {"tri = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1]; faces = [1, 2, 3, 1, 3, 6];\n"
     "my_model = hfConvMesh(x, tri, faces, w1, 0.5);"},
    {"r2 = [1, 0.5]; th = [90, 270]; k2 = [0, 0, 1, 1, 0, 0]; an = [0, 30];\n"
     "my_model = hfConvArc(x, v, r2, th, k2, an, w1, 0.3);"},
    {"r2 = [1, 0.5]; th = [400, 45]; k2 = [0, 0, 0, 0, 1, 0];\n"
     "my_model = hfConvArc(x, v, r2, th, k2, th, w1, 0.3) + hfConvArc(x, v, r2, th, k2, th, w1, "
     "0);"},
    {"my_model = hfA_Floor(3 * x[1]) + hfA_SmoothStep(x[2], -1, 1) + hfA_Modulo(x[3], 0.7) +\n"
     "hfA_Wave(x[1], 0, 1, 3) + hfA_Wave(x[2], 1, -1, x[3]) + hfA_Modulo(x[1], x[2]);"},
    {"d = hfA_Union(x[1], x[2], s, col, col2, 1); d = hfA_Union(x[2], x[3], s, col, col2, 3);\n"
     "my_model = d + hfA_Union(x[1], x[3], s, col, col2, x[2] * 3);"},
    {"keys = [-1.5, 0, 1.5]; d = hfA_LookUpTable(x[2], col, curve, keys);\n"
     "d = hfA_SmoothLookUpTable(x[1], col2, curve, keys); my_model = col[1] + col2[2];"},
    {"k5 = [0, 1, 4, 9, 16, 2, 3]; d = hfA_Spline(c, k5, x[3], -2, 2); my_model = c[1] + d;"},
    {"k5 = [0, 1, 4, 9, 16, 2, 3]; d = hfA_Spline(w1, k5, x[1], -1, 1.5); my_model = w1[2];"},
    {"blk = [0.5, 0.5, 0.5]; d = hfA_CheckerBoard(x, blk, c, q, col, col2); my_model = q[1];"},
    {"col[1] = x[1]; col[2] = x[2]; d = hfA_RGBToHSV(col, q); my_model = q[1] + q[2] + q[3];"},
    {"col[1] = 300 * x[1]; col[2] = x[2]; d = hfA_HSVToRGB(col, q); my_model = q[1] + q[3];"},
    {"col[1] = 1e9 * x[1]; col[2] = x[2]; d = hfA_HSVToRGB(col, q); my_model = q[2] + q[3];"},
    {"d = hfA_NoiseG(x, 2, 0.5) + hfA_NoiseG(x, x[1], x[2]); my_model = d;"},
    {"keys = [0, 0.3, 0.6]; d = hfA_Crackles(x, col, 2, curve, keys); my_model = col[1];"},
    {"keys = [0, 0.3, 0.6]; d = hfA_Circles(x, col, curve, keys); my_model = col[1] + col[2];"},
    {"my_model = hfDConeX(x, c, 0.5) + hfDConeY(x, c, x[1]) + hfDConeZ(x, c, 2);"},
    {"my_model = hfDTorusX(x, c, 1.5, 0.5) + hfDTorusY(x, c, 1, x[2]) + hfDTorusZ(x, c, 2, 1);"},
    {"my_model = hfDCylinder(x, c, col2, 0.5) + hfDCylinder(x, c, col, 1);"},
    {"my_model = hfDCylinder(x, c, q, 0.5);", false, true},
    {"my_model = hfDEllipsoid(x, c, 1, 2, 0.5) + hfDEllipsoid(x, c, 0.25, 0.32, 0.4);"},
    {"my_model = hfDEllipsoid(x, c, x[1], 2, 0.5) + hfDEllipsoid(x, c, 0, 1, 1);"},
    {"my_model = hfDUni(x[1], x[2], 0.5, 0.3) + hfDUni(x[1] - 1, 2 * x[2], 1, 0.7);"},
    {"my_model = hfDInt(x[1], x[2], 0.5, 0.3) + hfDInt(x[1] - 1, 2 * x[2], 1, 0.7);"},
    {"my_model = hfDSub(x[1], x[2], 0.5, 0.3) + hfDUni(x[1], x[2], x[3], 0.3);", false, true},
    {"my_model = hfDSub(x[1] + x[3], x[2], 0.25, 1.2) + hfDUni(x[1], 0, 0.5, 0.3);"},
    {"my_model = hfDBlendUni(x[1], x[2], 0.5) + hfDBlendInt(x[1] - 1, x[2], x[3]);"},
};

std::vector<glm::dvec3> test_points() {
    std::vector<glm::dvec3> points{{0, 0, 0},         {1, 0, 0},    {0, 1, 0},    {0, 0, 1},
                                   {0.5, -0.25, 0.1}, {-1, 0.5, 0}, {0, 0.25, 2}, {2.0 / 3, 0, 1}};
    // Where hfSuperell's whole powers of a ratio below EPS were 0 (ops::power's rule).
    points.push_back({1.8417158365746646e-06, -0.028383598954533195, -0.0096666879717499168});
    for (int i = 0; i < 125; ++i) {
        points.push_back({-2.0 + (i % 5) * 1.1, -2.0 + (i / 5 % 5) * 0.9, -2.0 + (i / 25) * 1.05});
    }
    return points;
}

std::string program_text(const ExpansionCase& c) {
    return std::string("my_model(x[3], a[1], s[3]) {\n") + k_prelude + c.body + "\n}\n";
}

class TapeExpansion : public ::testing::TestWithParam<ExpansionCase> {};

TEST_P(TapeExpansion, MatchesTheEvaluator) {
    const ExpansionCase& c = GetParam();
    const std::string text = program_text(c);
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(SourceFile{"test.hf", text}, options);
    ASSERT_TRUE(result.ok) << format_diagnostics(SourceFile{"test.hf", text}, result.diagnostics);
    const tape::LowerResult lowered = tape::lower(*result.program, {});
    if (c.no_tape) {
        EXPECT_FALSE(lowered.tape) << c.body;
        EXPECT_NE(lowered.reason.find("on the point has no tape form yet"), std::string::npos)
            << lowered.reason;
        return;
    }
    ASSERT_TRUE(lowered.tape) << c.body << ": " << lowered.reason;
    Evaluator evaluator(result.program, {});
    tape::PointEvaluator points(*lowered.tape);
    test::TapeComparison comparison;
    test::compare_tape(evaluator, points, test_points(), comparison);
    EXPECT_EQ(comparison.mismatches, 0) << c.body << ": " << comparison.first_mismatch;
    if (c.exact) {
        EXPECT_EQ(comparison.not_bit_equal, 0) << c.body;
    }
    EXPECT_LT(comparison.failed, comparison.points) << c.body << ": fails everywhere";
}

INSTANTIATE_TEST_SUITE_P(Library, TapeExpansion, ::testing::ValuesIn(k_cases),
                         [](const auto& test_info) {
                             return "case_" + std::to_string(test_info.index);
                         });

TEST(TapeExpansion, EveryExpansionHasACase) {
    for (const Builtin& builtin : builtins()) {
        if (tape::find_expansion(builtin.name) == nullptr) {
            continue;
        }
        const std::string call = std::string(builtin.display_name) + "(";
        bool found = false;
        for (const ExpansionCase& c : k_cases) {
            found = found || std::string(c.body).find(call) != std::string::npos;
        }
        EXPECT_TRUE(found) << builtin.display_name << " has a tape form but no case here";
    }
}

} // namespace
} // namespace hf
