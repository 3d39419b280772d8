// LIBRARY.md section 7: the attribute functions. Each row must have the reference's argument
// kinds (int_global.c) and mark the arrays the reference writes into. Every function
// (docs/semantics-attributes.md) must give the reference's value and arrays
// (src/hflibrary_lib/hfA_*.c, worked out by hand below, one line per case). Through the whole
// front end, every call compiles.
// The Perlin tables of hfA_NoiseP and hfA_Turbulence: the GLSL's copy is the CPU's.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/glsl_sources.hpp"
#include "hf2glsl/library/perlin.hpp"
#include "library_case.hpp"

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

/// A model that calls the function with `s` for the arrays it writes, `q` for the others and
/// numbers for its reals, and adds the result to a sphere: it must compile (its GLSL validated
/// too) and give the sphere's value plus the call's (that of the model `my_model = d`).
TEST_P(AttributesTest, CompilesAndAddsItsValue) {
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
    const std::string alone = "my_model(x[3], a[1], s[3]) {\n"
                              "    array q[3];\n"
                              "    q = [1, 2, 3];\n"
                              "    d = " +
                              call +
                              ";\n"
                              "    my_model = d;\n"
                              "}\n";
    options.emit_glsl = false;
    const CompileResult call_only = compile(SourceFile{"alone.hf", alone}, options);
    ASSERT_TRUE(call_only.ok);
    Evaluator call_evaluator(call_only.program, {});
    const double d = call_evaluator.value({0.5, 0.0, 0.0});
    if (std::isnan(d)) {
        // hfA_Lerp and hfA_Cerp with fmin = fmax: 0/0, as in the reference.
        EXPECT_TRUE(std::isnan(evaluator.value({0.5, 0.0, 0.0})));
    } else {
        EXPECT_DOUBLE_EQ(evaluator.value({0.5, 0.0, 0.0}), 0.75 + d);
    }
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

/// One call of an attribute function: its value and, when `written` >= 0, what the array
/// argument `written` (0-based) holds afterwards, and the same for `also_written` (hfA_Crackles
/// and hfA_Circles write two arrays). NaN and infinite values must match exactly.
struct AttributeCase {
    const char* function;
    std::vector<testing::TestArg> args;
    double value;
    int written = -1;
    std::vector<double> after = {};
    int also_written = -1;
    std::vector<double> also_after = {};
};

using testing::array;
using testing::real;

constexpr double k_nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf_value = std::numeric_limits<double>::infinity();
constexpr double k_half_pi = 1.5707963267948966;

using library::perlin_tables;

/// noise3 along one axis half way between lattice points 0 and 1 (the others at 0, so their
/// s_curve is 0): lerp(1/2, g0 / 2, -g1 / 2) = (g0 - g1) / 4 with the two lattice points'
/// gradient components along that axis. Along x the two points are p[p[0]] and p[p[1]]; along
/// z, p[p[0]] and the next entry.
double half_step_noise_x() {
    const auto& p = perlin_tables().permutation;
    const auto& g = perlin_tables().gradient;
    const double g0 = g[static_cast<std::size_t>(p[static_cast<std::size_t>(p[0])])][0];
    const double g1 = g[static_cast<std::size_t>(p[static_cast<std::size_t>(p[1])])][0];
    return 0.25 * (g0 - g1);
}

double half_step_noise_z() {
    const auto& p = perlin_tables().permutation;
    const auto& g = perlin_tables().gradient;
    const int b00 = p[static_cast<std::size_t>(p[0])];
    const double g0 = g[static_cast<std::size_t>(b00)][2];
    const double g1 = g[static_cast<std::size_t>((b00 + 1) % library::k_perlin_size)][2];
    return 0.25 * (g0 - g1);
}

/// Three colours and the keys 0, 0.4, 0.6, 1 of the pattern cases: 4 keys, so the reference's
/// write of 1.1 lands on element 5 (0-based 4), the second colour's green.
const std::vector<double> k_colours = {1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::vector<double> k_colours_after = {1, 0, 0, 0, 1.1, 0, 0, 0, 1};
const std::vector<double> k_keys = {0, 0.4, 0.6, 1};

// Values worked out from the reference's C code (src/hflibrary_lib/hfA_*.c); cases marked
// "hfsketch" are where the reference reads or writes past an array's end or never returns.
const AttributeCase k_cases[] = {
    // hfA_SetColor(f, s, r, g, b): s[1..3] = r, g, b where f >= 0; always 1.
    {"hfa_setcolor",
     {real(0.5), array({0, 0, 0}), real(0.9), real(0.1), real(0.2)},
     1,
     1,
     {0.9, 0.1, 0.2}},
    {"hfa_setcolor",
     {real(0), array({0, 0, 0}), real(0.9), real(0.1), real(0.2)},
     1,
     1,
     {0.9, 0.1, 0.2}},
    {"hfa_setcolor",
     {real(-0.01), array({7, 8, 9}), real(0.9), real(0.1), real(0.2)},
     1,
     1,
     {7, 8, 9}},
    {"hfa_setcolor",
     {real(1), array({1, 1, 1, 1}), real(0.9), real(0.1), real(0.2)},
     1,
     1,
     {0.9, 0.1, 0.2, 1}},
    // hfsketch: a short s gets only its own elements.
    {"hfa_setcolor", {real(1), array({5, 5}), real(0.9), real(0.1), real(0.2)}, 1, 1, {0.9, 0.1}},
    // hfA_SetAttributes(f, s, s1): s = s1 over the shorter length where f >= 0.
    {"hfa_setattributes", {real(1), array({0, 0, 0}), array({1, 2, 3})}, 1, 1, {1, 2, 3}},
    {"hfa_setattributes", {real(-1), array({0, 0, 0}), array({1, 2, 3})}, 1, 1, {0, 0, 0}},
    {"hfa_setattributes", {real(0), array({0, 0, 0, 0}), array({1, 2})}, 1, 1, {1, 2, 0, 0}},
    {"hfa_setattributes", {real(0), array({0}), array({4, 5, 6})}, 1, 1, {4}},
    // hfA_Lerp(s, s1, s2, f, fmin, fmax): t = (f - fmin) / (fmax - fmin) returned unclamped, s
    // = s1 for t < 0, s2 for t > 1.
    {"hfa_lerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(-0.5), real(-1), real(0)},
     0.5,
     0,
     {0.5, 0.5, 0.5}},
    {"hfa_lerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(-0.75), real(-1), real(0)},
     0.25,
     0,
     {0.25, 0.25, 0.75}},
    {"hfa_lerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(-2), real(-1), real(0)},
     -1,
     0,
     {0, 0, 1}},
    {"hfa_lerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(1), real(-1), real(0)},
     2,
     0,
     {1, 1, 0}},
    {"hfa_lerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(0), real(-1), real(0)},
     1,
     0,
     {1, 1, 0}},
    // fmin = fmax: C's division, no EPS rule (+inf: s2; 0/0: NaN everywhere).
    {"hfa_lerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(2), real(1), real(1)},
     k_inf_value,
     0,
     {1, 1, 0}},
    {"hfa_lerp",
     {array({9, 9}), array({0, 0}), array({1, 1}), real(1), real(1), real(1)},
     k_nan_value,
     0,
     {k_nan_value, k_nan_value}},
    // hfA_Cerp: t^2 (3 - 2t) replaces t before the tests.
    {"hfa_cerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(-0.5), real(-1), real(0)},
     0.5,
     0,
     {0.5, 0.5, 0.5}},
    {"hfa_cerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(-0.75), real(-1), real(0)},
     0.15625,
     0,
     {0.15625, 0.15625, 0.84375}},
    // t = -1 gives 5 (s2), t = 2 gives -4 (s1), t = 1.5 gives 0 (s1): the reference's order.
    {"hfa_cerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(-2), real(-1), real(0)},
     5,
     0,
     {1, 1, 0}},
    {"hfa_cerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(1), real(-1), real(0)},
     -4,
     0,
     {0, 0, 1}},
    {"hfa_cerp",
     {array({9, 9, 9}), array({0, 0, 1}), array({1, 1, 0}), real(0.5), real(-1), real(0)},
     0,
     0,
     {0, 0, 1}},
    // hfA_HSVToRGB(input, output): h in degrees, wrapped into [0, 360].
    {"hfa_hsvtorgb",
     {array({0.33, 0.9, 0.8}), array({0, 0, 0})},
     1,
     1,
     {0.8, (0.1 + 0.9 * 0.0055) * 0.8, 0.08}},
    {"hfa_hsvtorgb", {array({-60, 1, 1}), array({0, 0, 0})}, 1, 1, {1, 0, 1}},
    {"hfa_hsvtorgb", {array({420, 1, 1}), array({0, 0, 0})}, 1, 1, {1, 1, 0}},
    {"hfa_hsvtorgb", {array({-720, 1, 1}), array({0, 0, 0})}, 1, 1, {1, 0, 0}},
    {"hfa_hsvtorgb", {array({360, 1, 1}), array({0, 0, 0})}, 1, 1, {1, 0, 0}},
    {"hfa_hsvtorgb", {array({120, 1, 1}), array({0, 0, 0})}, 1, 1, {0, 1, 0}},
    {"hfa_hsvtorgb", {array({200, 0, 0.5}), array({0, 0, 0})}, 1, 1, {0.5, 0.5, 0.5}},
    {"hfa_hsvtorgb", {array({300, 0.5, 1}), array({0, 0, 0})}, 1, 1, {1, 0.5, 1}},
    // hfsketch: the reference's loop never ends for such h; fmod gives 280 degrees.
    {"hfa_hsvtorgb", {array({1e12, 1, 1}), array({0, 0, 0})}, 1, 1, {40.0 / 60.0, 0, 1}},
    // hfA_RGBToHSV(input, output)
    {"hfa_rgbtohsv", {array({1, 0, 0}), array({9, 9, 9})}, 1, 1, {0, 1, 1}},
    {"hfa_rgbtohsv", {array({0, 1, 0}), array({9, 9, 9})}, 1, 1, {120, 1, 1}},
    {"hfa_rgbtohsv", {array({0, 0, 1}), array({9, 9, 9})}, 1, 1, {240, 1, 1}},
    {"hfa_rgbtohsv", {array({1, 1, 0}), array({9, 9, 9})}, 1, 1, {60, 1, 1}},
    // magenta: only the red test applies (max = b = r), so h = -60, not 300.
    {"hfa_rgbtohsv", {array({1, 0, 1}), array({9, 9, 9})}, 1, 1, {-60, 1, 1}},
    {"hfa_rgbtohsv", {array({0.2, 0.4, 0.6}), array({9, 9, 9})}, 1, 1, {210, 0.4 / 0.6, 0.6}},
    {"hfa_rgbtohsv", {array({0.5, 0.5, 0.5}), array({9, 9, 9})}, 1, 1, {0, 0, 0.5}},
    {"hfa_rgbtohsv", {array({0, 0, 0}), array({9, 9, 9})}, 1, 1, {0, 0, 0}},
    // Toolbox: values only.
    {"hfa_clamp", {real(0.5), real(0), real(1)}, 0.5},
    {"hfa_clamp", {real(-1), real(0), real(1)}, 0},
    {"hfa_clamp", {real(2), real(0), real(1)}, 1},
    {"hfa_clamp", {real(0.5), real(1), real(0)}, 1},
    {"hfa_clamp", {real(2), real(1), real(0)}, 0},
    {"hfa_floor", {real(1.7)}, 1},
    {"hfa_floor", {real(-1.5)}, -1},
    {"hfa_floor", {real(-0.5)}, 0},
    {"hfa_floor", {real(3)}, 3},
    // (int) of a value beyond int: INT_MIN on x86-64, where the reference runs.
    {"hfa_floor", {real(1e10)}, -2147483648.0},
    {"hfa_pulse", {real(0.5), real(0), real(1)}, 1},
    {"hfa_pulse", {real(0), real(0), real(1)}, 1},
    {"hfa_pulse", {real(1), real(0), real(1)}, 1},
    {"hfa_pulse", {real(-0.1), real(0), real(1)}, 0},
    {"hfa_pulse", {real(1.1), real(0), real(1)}, 0},
    {"hfa_step", {real(0.5), real(1)}, 0},
    {"hfa_step", {real(1), real(1)}, 1},
    {"hfa_step", {real(2), real(1)}, 1},
    {"hfa_smoothstep", {real(0.5), real(0), real(1)}, 0.5},
    {"hfa_smoothstep", {real(0.25), real(0), real(1)}, 0.15625},
    {"hfa_smoothstep", {real(1), real(0), real(1)}, 1},
    {"hfa_smoothstep", {real(2), real(0), real(1)}, 1},
    {"hfa_smoothstep", {real(-1), real(0), real(1)}, 0},
    {"hfa_smoothstep", {real(3), real(2), real(4)}, 0.5},
    {"hfa_modulo", {real(5.5), real(2)}, 1.5},
    {"hfa_modulo", {real(-5.5), real(2)}, 0.5},
    {"hfa_modulo", {real(5.5), real(-2)}, 1.5},
    {"hfa_modulo", {real(-5.5), real(-2)}, -3.5},
    {"hfa_modulo", {real(4), real(2)}, 0},
    {"hfa_modulo", {real(3), real(0)}, 3},
    // hfA_Wave(x, borne1, borne2, freq)
    {"hfa_wave", {real(0), real(0), real(1), real(1)}, 0.5},
    {"hfa_wave", {real(k_half_pi), real(0), real(1), real(1)}, 1},
    {"hfa_wave", {real(k_half_pi), real(2), real(1), real(1)}, 2},
    {"hfa_wave", {real(1), real(2), real(1), real(-k_half_pi)}, 1},
    // hfA_Union(f1, f2, output, input1, input2, operator): returns f1 + f2 + sqrt(f1^2 + f2^2).
    {"hfa_union",
     {real(1), real(-1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(2)},
     std::sqrt(2.0),
     2,
     {1, 5, 0}},
    {"hfa_union",
     {real(-1), real(2), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(2)},
     1 + std::sqrt(5.0),
     2,
     {0, 2, 3}},
    {"hfa_union",
     {real(1), real(1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(0)},
     2 + std::sqrt(2.0),
     2,
     {1, 5, 0}},
    {"hfa_union",
     {real(1), real(1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(1)},
     2 + std::sqrt(2.0),
     2,
     {0, 2, 3}},
    {"hfa_union",
     {real(1), real(1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(2)},
     2 + std::sqrt(2.0),
     2,
     {1, 7, 3}},
    {"hfa_union",
     {real(1), real(1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(3)},
     2 + std::sqrt(2.0),
     2,
     {0, 2, 0}},
    {"hfa_union",
     {real(1), real(1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(4)},
     2 + std::sqrt(2.0),
     2,
     {1, 5, 3}},
    {"hfa_union",
     {real(1), real(1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(7)},
     2 + std::sqrt(2.0),
     2,
     {9, 9, 9}},
    {"hfa_union",
     {real(-1), real(-1), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(2)},
     std::sqrt(2.0) - 2,
     2,
     {9, 9, 9}},
    {"hfa_union",
     {real(0), real(0), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(2)},
     0,
     2,
     {1, 7, 3}},
    {"hfa_union",
     {real(-1), real(0), array({9, 9, 9}), array({1, 5, 0}), array({0, 2, 3}), real(2)},
     0,
     2,
     {0, 2, 3}},
    // hfA_LookUpTable(t, output, input_attr, input_map): keys 0, 1, 2; t < the first key and t >=
    // the last give the last entry.
    {"hfa_lookuptable",
     {real(0.5), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {1, 0, 0}},
    {"hfa_lookuptable",
     {real(1), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 1, 0}},
    {"hfa_lookuptable",
     {real(1.5), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 1, 0}},
    {"hfa_lookuptable",
     {real(2), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 0, 1}},
    {"hfa_lookuptable",
     {real(5), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 0, 1}},
    {"hfa_lookuptable",
     {real(-1), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 0, 1}},
    {"hfa_lookuptable",
     {real(1.2), array({9, 9}), array({1, 2, 3, 4, 5, 6}), array({0, 1, 2})},
     1,
     1,
     {3, 4}},
    {"hfa_smoothlookuptable",
     {real(0), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {1, 0, 0}},
    {"hfa_smoothlookuptable",
     {real(0.5), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0.5, 0.5, 0}},
    {"hfa_smoothlookuptable",
     {real(1.25), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 0.75, 0.25}},
    {"hfa_smoothlookuptable",
     {real(2), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 0, 1}},
    {"hfa_smoothlookuptable",
     {real(-1), array({9, 9, 9}), array({1, 0, 0, 0, 1, 0, 0, 0, 1}), array({0, 1, 2})},
     1,
     1,
     {0, 0, 1}},
    // hfA_Spline(s, knots, x, xmin, xmax): Catmull-Rom through the squares 0, 1, 4, ... (which it
    // reproduces: u spans the inner knots 1 .. size-2).
    {"hfa_spline",
     {array({9}), array({0, 1, 4, 9, 16}), real(0.25), real(0), real(1)},
     1,
     0,
     {2.25}},
    {"hfa_spline",
     {array({9}), array({0, 1, 4, 9, 16}), real(0.75), real(0), real(1)},
     1,
     0,
     {6.25}},
    {"hfa_spline", {array({9}), array({0, 1, 4, 9, 16}), real(0), real(0), real(1)}, 1, 0, {1}},
    {"hfa_spline", {array({9}), array({0, 1, 4, 9, 16}), real(-0.5), real(0), real(1)}, 1, 0, {0}},
    {"hfa_spline", {array({9}), array({0, 1, 4, 9, 16}), real(1.5), real(0), real(1)}, 1, 0, {16}},
    {"hfa_spline",
     {array({9}), array({0, 1, 4, 9, 16, 25, 36}), real(0.5), real(0), real(1)},
     1,
     0,
     {9}},
    // u = 1: the reference goes three spans back and extrapolates span 1 to x = 3: 25 = 5^2.
    {"hfa_spline",
     {array({9}), array({0, 1, 4, 9, 16, 25, 36}), real(1), real(0), real(1)},
     1,
     0,
     {25}},
    {"hfa_spline",
     {array({9, 9}), array({0, 0, 1, 10, 4, 40, 9, 90, 16, 160}), real(2.5), real(2), real(4)},
     1,
     0,
     {2.25, 22.5}},
    // hfA_CheckerBoard(x, block_size, gap_size, output, input_block, input_gap): cells of 2, the
    // block part open (0, 1) per axis.
    {"hfa_checkerboard",
     {array({0.5, 0.5, 0.5}), array({1, 1, 1}), array({1, 1, 1}), array({9, 9, 9}),
      array({1, 0, 0}), array({0, 0, 1})},
     1,
     3,
     {1, 0, 0}},
    {"hfa_checkerboard",
     {array({1.5, 0.5, 0.5}), array({1, 1, 1}), array({1, 1, 1}), array({9, 9, 9}),
      array({1, 0, 0}), array({0, 0, 1})},
     1,
     3,
     {0, 0, 1}},
    {"hfa_checkerboard",
     {array({2.5, 0.5, -1.5}), array({1, 1, 1}), array({1, 1, 1}), array({9, 9, 9}),
      array({1, 0, 0}), array({0, 0, 1})},
     1,
     3,
     {1, 0, 0}},
    {"hfa_checkerboard",
     {array({1, 0.5, 0.5}), array({1, 1, 1}), array({1, 1, 1}), array({9, 9, 9}), array({1, 0, 0}),
      array({0, 0, 1})},
     1,
     3,
     {0, 0, 1}},
    {"hfa_checkerboard",
     {array({0, 0.5, 0.5}), array({1, 1, 1}), array({1, 1, 1}), array({9, 9, 9}), array({1, 0, 0}),
      array({0, 0, 1})},
     1,
     3,
     {0, 0, 1}},
    {"hfa_checkerboard",
     {array({0.5, 0.5, 0.5}), array({1, 1, 1}), array({1, 1, 1}), array({9, 9, 9}),
      array({1, 0, 0}), array({0, 0})},
     1,
     3,
     {9, 9, 9}},
    // hfA_NoiseG(x, freq, phase): 0 at the origin is the middle of [0, 1]; at (pi/2, pi/2, pi/2)
    // with phase 0 each factor is 1 + sin(pi/2 / 1.35) / 1.17.
    {"hfa_noiseg", {array({0, 0, 0}), real(1), real(1)}, 0.5},
    {"hfa_noiseg", {array({k_half_pi, 0, 0}), real(1), real(0)}, 0.5},
    {"hfa_noiseg",
     {array({k_half_pi, k_half_pi, k_half_pi}), real(1), real(0)},
     (std::pow(1 + std::sin(k_half_pi / 1.35) / 1.17, 3) + std::pow(2.17 / 1.17, 3)) /
         (2 * std::pow(2.17 / 1.17, 3))},
    // hfA_NoiseP(x): noise3 is 0 at every lattice point (r0 = 0 on each axis: s_curve 0 picks
    // the corner, whose offset is 0), also where t = x + 4096 < 0; half way between two it is a
    // difference of the hfsketch table's gradients.
    {"hfa_noisep", {array({0, 0, 0})}, 0},
    {"hfa_noisep", {array({1, 2, 3})}, 0},
    {"hfa_noisep", {array({-5000, 7, 100})}, 0},
    {"hfa_noisep", {array({0.5, 0, 0})}, half_step_noise_x()},
    {"hfa_noisep", {array({0, 0, 0.5})}, half_step_noise_z()},
    // hfsketch: 0 past the end of a short x.
    {"hfa_noisep", {array({0.5})}, half_step_noise_x()},
    {"hfa_noisep", {array({0.5, 0, 0, 9})}, half_step_noise_x()},
    // hfA_Turbulence(x, freq): sum of |2 noise3(freq x) - 1| / freq for freq, freq/2, ... >= 1;
    // at lattice points each term is 1 / freq.
    {"hfa_turbulence", {array({0, 0, 0}), real(1)}, 1},
    {"hfa_turbulence", {array({1, 2, 3}), real(4)}, 0.25 + 0.5 + 1},
    {"hfa_turbulence", {array({2, 4, 0}), real(3)}, 1.0 / 3.0 + 1.0 / 1.5},
    {"hfa_turbulence", {array({0.5, 0, 0}), real(1)}, std::abs(2 * half_step_noise_x() - 1)},
    {"hfa_turbulence", {array({0.5, 0, 0}), real(2)}, 0.5 + std::abs(2 * half_step_noise_x() - 1)},
    {"hfa_turbulence", {array({0.5, 0, 0}), real(0.99)}, 0},
    {"hfa_turbulence", {array({0.5, 0, 0}), real(-k_inf_value)}, 0},
    {"hfa_turbulence", {array({0.5, 0, 0}), real(k_nan_value)}, 0},
    // hfsketch: the reference's loop never ends for freq = +inf.
    {"hfa_turbulence", {array({0.5, 0, 0}), real(k_inf_value)}, k_nan_value},
    {"hfa_turbulence", {array({}), real(2)}, 1.5},
    // hfA_Crackles(x, output, freq, input_attr, input_map): at the origin (or with freq 0) every
    // sine is 0, Gardner's series 1/2, the three mixtures 0 and cycle(0) = 1/2: the band [0.4,
    // 0.6), the second colour, whose green the write of 1.1 has just set.
    {"hfa_crackles",
     {array({0, 0, 0}), array({9, 9, 9}), real(3), array(k_colours), array(k_keys)},
     1,
     1,
     {0, 1.1, 0},
     3,
     k_colours_after},
    {"hfa_crackles",
     {array({1, -2, 3}), array({9, 9, 9}), real(0), array(k_colours), array(k_keys)},
     1,
     1,
     {0, 1.1, 0},
     3,
     k_colours_after},
    // 3 keys: the write lands on element 4, the second colour's red.
    {"hfa_crackles",
     {array({0, 0, 0}), array({9, 9, 9}), real(1), array(k_colours), array({0, 0.5, 1})},
     1,
     1,
     {1.1, 1, 0},
     3,
     {1, 0, 0, 1.1, 1, 0, 0, 0, 1}},
    // No band holds 1/2: the output stays.
    {"hfa_crackles",
     {array({0, 0, 0}), array({9, 9, 9}), real(1), array(k_colours), array({0.6, 1})},
     1,
     1,
     {9, 9, 9},
     3,
     {1, 0, 1.1, 0, 1, 0, 0, 0, 1}},
    // Keys out of order: every band that holds 1/2 writes, so the last ([0, 1) the second time).
    {"hfa_crackles",
     {array({0, 0, 0}), array({9}), real(1), array({10, 20, 30, 40, 50}), array({0, 1, 0, 1})},
     1,
     1,
     {30},
     3,
     {10, 20, 30, 40, 1.1}},
    // hfsketch: the write past input_attr's end is dropped, and the entry past it reads 0.
    {"hfa_crackles",
     {array({0, 0, 0}), array({9, 9, 9}), real(1), array({1, 2, 3}), array(k_keys)},
     1,
     1,
     {0, 0, 0},
     3,
     {1, 2, 3}},
    // hfA_Circles(x, output, input_attr, input_map): |x| modulo 1 picks the band.
    {"hfa_circles",
     {array({1.5, 2, 0}), array({9, 9, 9}), array(k_colours), array(k_keys)},
     1,
     1,
     {0, 1.1, 0},
     2,
     k_colours_after},
    {"hfa_circles",
     {array({3, 4, 12}), array({9, 9, 9}), array(k_colours), array(k_keys)},
     1,
     1,
     {1, 0, 0},
     2,
     k_colours_after},
    {"hfa_circles",
     {array({0, 0, -2.75}), array({9, 9, 9}), array(k_colours), array(k_keys)},
     1,
     1,
     {0, 0, 1},
     2,
     k_colours_after},
    {"hfa_circles",
     {array({0, 0.4, 0}), array({9, 9, 9}), array(k_colours), array(k_keys)},
     1,
     1,
     {0, 1.1, 0},
     2,
     k_colours_after},
    // Keys out of order: the first band that holds 1/2.
    {"hfa_circles",
     {array({0.5, 0, 0}), array({9}), array({10, 20, 30, 40, 50}), array({0, 1, 0, 1})},
     1,
     1,
     {10},
     2,
     {10, 20, 30, 40, 1.1}},
    // An infinite x: fmod(inf, 1) is NaN, in no band; the write still happens.
    {"hfa_circles",
     {array({k_inf_value, 0, 0}), array({9, 9, 9}), array(k_colours), array(k_keys)},
     1,
     1,
     {9, 9, 9},
     2,
     k_colours_after},
    // hfsketch: x shorter than 3 reads 0; the write past input_attr's end is dropped.
    {"hfa_circles",
     {array({0.25}), array({9, 9, 9}), array({1, 2, 3}), array(k_keys)},
     1,
     1,
     {1, 2, 3},
     2,
     {1, 2, 3}},
};

void expect_number(double got, double want, const std::string& what) {
    if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got)) << what << ": " << got;
    } else if (std::isinf(want)) {
        EXPECT_EQ(got, want) << what;
    } else {
        EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::abs(want))) << what;
    }
}

class AttributeCaseTest : public ::testing::TestWithParam<AttributeCase> {};

std::string attribute_case_name(const ::testing::TestParamInfo<AttributeCase>& info) {
    return std::string(info.param.function) + "_" + std::to_string(info.index);
}

TEST_P(AttributeCaseTest, ComputesAsTheReference) {
    const AttributeCase& c = GetParam();
    const Builtin* row = find_builtin(c.function);
    ASSERT_NE(row, nullptr);
    ASSERT_EQ(row->params.size(), c.args.size());
    std::vector<testing::TestArg> args = c.args;
    std::vector<ArgValue> values;
    for (std::size_t k = 0; k < args.size(); ++k) {
        ASSERT_EQ(args[k].is_array, row->params[k].kind == ArgKind::Array) << "argument " << k + 1;
        values.push_back(args[k].is_array ? ArgValue{0.0, args[k].array.data(),
                                                     static_cast<int>(args[k].array.size())}
                                          : ArgValue{args[k].real, nullptr, 0});
    }
    EvalStatus status;
    const double value = row->cpu(values, status);
    EXPECT_FALSE(status.failed());
    expect_number(value, c.value, "value");
    for (std::size_t k = 0; k < args.size(); ++k) {
        const int index = static_cast<int>(k);
        if (index == c.written || index == c.also_written) {
            const std::vector<double>& after = index == c.written ? c.after : c.also_after;
            ASSERT_EQ(args[k].array.size(), after.size());
            for (std::size_t i = 0; i < after.size(); ++i) {
                expect_number(args[k].array[i], after[i],
                              "element " + std::to_string(i + 1) + " of argument " +
                                  std::to_string(k + 1));
            }
        } else {
            EXPECT_EQ(args[k].array, c.args[k].array) << "argument " << k + 1 << " is only read";
        }
    }
}

/// The interval form contains the point values around the same arguments (docs/interval.md).
TEST_P(AttributeCaseTest, IntervalFormContainsPointValues) {
    const AttributeCase& c = GetParam();
    testing::check_interval_forms(testing::value_case(c.function, c.args, c.value));
}

INSTANTIATE_TEST_SUITE_P(Table, AttributeCaseTest, ::testing::ValuesIn(k_cases),
                         attribute_case_name);

/// A row's value at x (hfA_NoiseP) or at x and freq (hfA_Turbulence).
double noise_value(const char* function, std::vector<double> x, double freq = 0.0) {
    const Builtin* row = find_builtin(function);
    std::vector<ArgValue> values = {{0.0, x.data(), static_cast<int>(x.size())}, {freq}};
    EvalStatus status;
    return row->cpu(std::span<const ArgValue>(values.data(), row->params.size()), status);
}

/// The tables: a permutation of 0 .. 255 and unit gradients, none of them 0 (which the
/// reference's normalize3 would make NaN).
TEST(PerlinTables, HoldAPermutationAndUnitGradients) {
    const library::PerlinTables& tables = perlin_tables();
    std::vector<int> sorted(tables.permutation.begin(), tables.permutation.end());
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> identity(sorted.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_EQ(sorted, identity);
    EXPECT_NE(std::vector<int>(tables.permutation.begin(), tables.permutation.end()), identity)
        << "shuffled";
    for (const auto& g : tables.gradient) {
        const double x = g[0];
        const double y = g[1];
        const double z = g[2];
        EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), 1.0, 1e-6);
    }
}

/// glsl/library/perlin_tables.glsl (as built in) is the text perlin_tables_glsl() makes of the
/// CPU's tables. HFSKETCH_UPDATE_PERLIN_TABLES=1 rewrites the file in the source tree
/// (scripts/update_perlin_tables.sh; rebuild after).
TEST(PerlinTables, GlslFileIsGeneratedFromTheCpuTables) {
    const std::string expected = library::perlin_tables_glsl();
    const char* update = std::getenv("HFSKETCH_UPDATE_PERLIN_TABLES");
    if (update != nullptr && std::string(update) == "1") {
        std::ofstream(std::string(HFSKETCH_GLSL_LIBRARY_DIR) + "/perlin_tables.glsl",
                      std::ios::binary)
            << expected;
        return;
    }
    EXPECT_EQ(glsl_source("library/perlin_tables.glsl"), expected)
        << "run scripts/update_perlin_tables.sh and rebuild";
}

/// The GLSL's numbers, read as a compiler reads a float literal (the nearest float), are the
/// CPU's table entries bit for bit.
TEST(PerlinTables, GlslNumbersAreTheCpuNumbers) {
    const std::string text = glsl_source("library/perlin_tables.glsl");
    const library::PerlinTables& tables = perlin_tables();
    std::size_t at = text.find("int[256](");
    ASSERT_NE(at, std::string::npos);
    const char* cursor = text.c_str() + at + 9;
    for (const int entry : tables.permutation) {
        char* end = nullptr;
        EXPECT_EQ(std::strtol(cursor, &end, 10), entry);
        cursor = end + 1; // the comma (or the closing parenthesis)
    }
    at = text.find("vec3[256](");
    ASSERT_NE(at, std::string::npos);
    int gradients = 0;
    for (std::size_t open = text.find("vec3(", at); open != std::string::npos;
         open = text.find("vec3(", open + 1)) {
        ASSERT_LT(gradients, library::k_perlin_size);
        cursor = text.c_str() + open + 5;
        for (const float component : tables.gradient[static_cast<std::size_t>(gradients)]) {
            char* end = nullptr;
            EXPECT_EQ(std::strtof(cursor, &end), component) << "gradient " << gradients;
            cursor = end + 1;
        }
        ++gradients;
    }
    EXPECT_EQ(gradients, library::k_perlin_size);
}

/// hfA_NoiseP and hfA_Turbulence at random points: the same value each time, noise3 within
/// [-1, 1] (for unit gradients it stays within sqrt(3)/2), turbulence within [0, 2 (2 + 1)) and
/// continuous across the lattice's cell walls.
TEST(PerlinNoise, IsDeterministicBoundedAndContinuous) {
    std::mt19937 bits(20261221u);
    const auto coordinate = [&] { return -8.0 + 16.0 * static_cast<double>(bits()) * 0x1p-32; };
    double largest = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const std::vector<double> x = {coordinate(), coordinate(), coordinate()};
        const double noise = noise_value("hfa_noisep", x);
        EXPECT_EQ(noise_value("hfa_noisep", x), noise);
        largest = std::max(largest, std::abs(noise));
        const double turbulence = noise_value("hfa_turbulence", x, 16.0);
        EXPECT_EQ(noise_value("hfa_turbulence", x, 16.0), turbulence);
        EXPECT_GE(turbulence, 0.0);
        EXPECT_LT(turbulence, 6.0);
        const double wall = std::floor(x[0]);
        EXPECT_NEAR(noise_value("hfa_noisep", {wall - 1e-9, x[1], x[2]}),
                    noise_value("hfa_noisep", {wall + 1e-9, x[1], x[2]}), 1e-8);
    }
    EXPECT_LE(largest, std::sqrt(3.0) / 2.0);
    EXPECT_GT(largest, 0.2) << "not flat";
}

} // namespace
} // namespace hf
