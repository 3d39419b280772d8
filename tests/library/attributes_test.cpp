// LIBRARY.md section 7: the attribute functions. Each row must have the reference's argument
// kinds (int_global.c), mark the arrays the reference writes into, and, until colour output
// exists, evaluate to 0 without touching its arrays, on the CPU and through the whole front end.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"

namespace hf {
namespace {

/// One attribute function: its kinds in HyperFun order ('R' real, 'A' array, 'W' an array the
/// reference writes into).
struct AttributeRow {
    const char* name;
    const char* display_name;
    const char* kinds;
};

const AttributeRow k_rows[] = {
    {"hfa_wave", "hfA_Wave", "RRRR"},
    {"hfa_checkerboard", "hfA_CheckerBoard", "AAAWAA"},
    {"hfa_union", "hfA_Union", "RRWAAR"},
    {"hfa_crackles", "hfA_Crackles", "AWRWA"},
    {"hfa_circles", "hfA_Circles", "AWWA"},
    {"hfa_noiseg", "hfA_NoiseG", "ARR"},
    {"hfa_noisep", "hfA_NoiseP", "A"},
    {"hfa_turbulence", "hfA_Turbulence", "AR"},
    {"hfa_setcolor", "hfA_SetColor", "RWRRR"},
    {"hfa_setattributes", "hfA_SetAttributes", "RWA"},
    {"hfa_lerp", "hfA_Lerp", "WAARRR"},
    {"hfa_cerp", "hfA_Cerp", "WAARRR"},
    {"hfa_clamp", "hfA_Clamp", "RRR"},
    {"hfa_floor", "hfA_Floor", "R"},
    {"hfa_pulse", "hfA_Pulse", "RRR"},
    {"hfa_lookuptable", "hfA_LookUpTable", "RWAA"},
    {"hfa_smoothlookuptable", "hfA_SmoothLookUpTable", "RWAA"},
    {"hfa_step", "hfA_Step", "RR"},
    {"hfa_smoothstep", "hfA_SmoothStep", "RRR"},
    {"hfa_modulo", "hfA_Modulo", "RR"},
    {"hfa_spline", "hfA_Spline", "WARRR"},
    {"hfa_rgbtohsv", "hfA_RGBToHSV", "AW"},
    {"hfa_hsvtorgb", "hfA_HSVToRGB", "AW"},
};

class AttributesTest : public ::testing::TestWithParam<AttributeRow> {};

std::string row_name(const ::testing::TestParamInfo<AttributeRow>& info) { return info.param.name; }

TEST_P(AttributesTest, HasTheReferenceKinds) {
    const AttributeRow& expected = GetParam();
    const Builtin* row = find_builtin(expected.name);
    ASSERT_NE(row, nullptr);
    EXPECT_EQ(row->display_name, expected.display_name);
    EXPECT_EQ(row->group, BuiltinGroup::Attribute);
    const std::string kinds = expected.kinds;
    ASSERT_EQ(row->params.size(), kinds.size()) << "arity";
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        SCOPED_TRACE("argument " + std::to_string(k + 1));
        EXPECT_EQ(row->params[k].kind, kinds[k] == 'R' ? ArgKind::Real : ArgKind::Array);
        EXPECT_EQ(row->params[k].mutated, kinds[k] == 'W');
        if (kinds[k] != 'R') {
            EXPECT_TRUE(row->params[k].length.any);
        }
    }
}

TEST_P(AttributesTest, EvaluatesToZeroAndLeavesItsArrays) {
    const Builtin* row = find_builtin(GetParam().name);
    ASSERT_NE(row, nullptr);
    std::vector<std::vector<double>> arrays(row->params.size(), {0.25, 0.5, 0.75});
    std::vector<ArgValue> args;
    for (std::size_t k = 0; k < row->params.size(); ++k) {
        args.push_back(row->params[k].kind == ArgKind::Array
                           ? ArgValue{0.0, arrays[k].data(), static_cast<int>(arrays[k].size())}
                           : ArgValue{0.5, nullptr, 0});
    }
    EvalStatus status;
    EXPECT_EQ(row->cpu(args, status), 0.0);
    EXPECT_FALSE(status.failed());
    for (const std::vector<double>& array : arrays) {
        EXPECT_EQ(array, (std::vector<double>{0.25, 0.5, 0.75}));
    }
}

/// A model that calls the function with `s` for the arrays it writes, `q` for the others and
/// numbers for its reals, and adds the result to a sphere: it must compile (its GLSL validated
/// too) and keep the sphere's value.
TEST_P(AttributesTest, CompilesAndLeavesTheModelAlone) {
    const AttributeRow& row = GetParam();
    const std::string kinds = row.kinds;
    std::string call = std::string(row.display_name) + "(";
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        call += k > 0 ? ", " : "";
        call += kinds[k] == 'R' ? "0.5" : (kinds[k] == 'W' ? "s" : "q");
    }
    call += ")";
    const std::string text = "my_model(x[3], a[1], s[3]) {\n"
                             "    array q[3];\n"
                             "    q = [1, 2, 3];\n"
                             "    d = " +
                             call +
                             ";\n"
                             "    my_model = 1 - x[1]*x[1] - x[2]*x[2] - x[3]*x[3] + d;\n"
                             "}\n";
    CompileOptions options;
    const CompileResult result = compile(SourceFile{"attributes.hf", text}, options);
    ASSERT_TRUE(result.ok) << text
                           << (result.diagnostics.empty() ? std::string()
                                                          : result.diagnostics.front().message);
    EXPECT_NE(result.glsl.find(std::string(find_builtin(row.name)->glsl_name)), std::string::npos)
        << "the call is in the GLSL";
    Evaluator evaluator(result.program, {});
    EXPECT_DOUBLE_EQ(evaluator.value({0.5, 0.0, 0.0}), 0.75);
}

INSTANTIATE_TEST_SUITE_P(Table, AttributesTest, ::testing::ValuesIn(k_rows), row_name);

TEST(Attributes, EveryAttributeRowIsListed) {
    std::size_t count = 0;
    for (const Builtin& row : builtins()) {
        count += row.group == BuiltinGroup::Attribute ? 1 : 0;
    }
    EXPECT_EQ(count, std::size(k_rows));
}

/// Wrong kinds are the checker's errors, with the checker's wording.
TEST(Attributes, RejectsWrongKinds) {
    const struct {
        const char* call;
        const char* message;
    } cases[] = {
        {"hfA_SetColor(1, 2, 1, 0, 0)", "argument 2 of hfA_SetColor must be the name of an array"},
        {"hfA_Floor(s)", "argument 1 of hfA_Floor must be a number, but 's' is an array"},
        {"hfA_SmoothStep(1, 2, 3, 4, 5, 6)", "hfA_SmoothStep takes 3 arguments but 6 were given"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.call);
        const std::string text = "my_model(x[3], a[1], s[3]) {\n    d = " + std::string(c.call) +
                                 ";\n    my_model = d;\n}\n";
        CompileOptions options;
        options.emit_glsl = false;
        const CompileResult result = compile(SourceFile{"attributes.hf", text}, options);
        ASSERT_FALSE(result.ok);
        ASSERT_FALSE(result.diagnostics.empty());
        EXPECT_EQ(result.diagnostics.front().message, c.message);
    }
}

} // namespace
} // namespace hf
