// tape::constant_array_arguments (hf2glsl/tape/lower.hpp): the whole-array arguments that hold
// the same constants at every evaluation of their call, for any point and any a[], which the
// GLSL emitter passes as GLSL constants.

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/tape/lower.hpp"

namespace hf::tape {
namespace {

// Argument index -> constants, of every call of `text` (the program kept alive by `program`).
std::map<std::size_t, std::vector<std::vector<double>>>
constant_arguments(const std::string& text, std::shared_ptr<const CheckedProgram>& program) {
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(SourceFile{"test.hf", text}, options);
    EXPECT_TRUE(result.ok) << format_diagnostics(SourceFile{"test.hf", text}, result.diagnostics);
    std::map<std::size_t, std::vector<std::vector<double>>> by_index;
    if (!result.ok) {
        return by_index;
    }
    program = result.program;
    for (const auto& [argument, values] : constant_array_arguments(*program)) {
        by_index[argument.second].push_back(values);
    }
    return by_index;
}

TEST(ConstantArrayArguments, AnArrayFilledByALoopOverConstantsIsConstant) {
    std::shared_ptr<const CheckedProgram> program;
    const auto found =
        constant_arguments("m(x[3], a[1]) { array b[6], e[6], w[2];\n"
                           "i = 0;\n"
                           "while i < 2 loop\n"
                           "  b[3 * i + 1] = i; b[3 * i + 2] = 0; b[3 * i + 3] = 0;\n"
                           "  e[3 * i + 1] = i; e[3 * i + 2] = 1; e[3 * i + 3] = 0;\n"
                           "  w[i + 1] = 2; i = i + 1;\n"
                           "endloop;\n"
                           "m = hfConvLine(x, b, e, w, 0.1); }\n",
                           program);
    using Values = std::vector<std::vector<double>>;
    EXPECT_EQ(found.count(0), 0u) << "x is the point";
    EXPECT_EQ(found.at(1), (Values{{0, 0, 0, 1, 0, 0}}));
    EXPECT_EQ(found.at(2), (Values{{0, 1, 0, 1, 1, 0}}));
    EXPECT_EQ(found.at(3), (Values{{2, 2}}));
}

// The constants found for hfSphere's centre (argument 1) in `main_body`, after an object Ball
// whose centre is its a[1].
std::vector<std::vector<double>> sphere_centres(const std::string& main_body) {
    std::shared_ptr<const CheckedProgram> program;
    auto found =
        constant_arguments("Ball(x[3], a[1]) { array c[3]; c[1] = a[1]; c[2] = 0; c[3] = 0;\n"
                           "Ball = hfSphere(x, c, 1); }\n"
                           "my_model(x[3], a[1]) { array p[3], r[1], t[1];\n" +
                               main_body + " }\n",
                           program);
    return found[1];
}

TEST(ConstantArrayArguments, AnArrayOfTheParametersIsNot) {
    EXPECT_TRUE(
        sphere_centres("p[1] = a[1]; p[2] = 0; p[3] = 0; my_model = hfSphere(x, p, 1);").empty());
}

TEST(ConstantArrayArguments, AnArraySetInABranchOnThePointIsNot) {
    EXPECT_TRUE(sphere_centres("if x[1] > 0 then p = [1, 0, 0]; else p = [2, 0, 0]; endif;\n"
                               "my_model = hfSphere(x, p, 1);")
                    .empty());
}

TEST(ConstantArrayArguments, ACallWhoseEvaluationsDisagreeIsNot) {
    EXPECT_TRUE(sphere_centres("r[1] = 1; t[1] = 2; my_model = Ball(x, r) | Ball(x, t);").empty());
    EXPECT_EQ(sphere_centres("r[1] = 1; t[1] = 1; my_model = Ball(x, r) | Ball(x, t);"),
              (std::vector<std::vector<double>>{{1, 0, 0}}));
}

TEST(ConstantArrayArguments, APartlyAssignedArrayIsNot) {
    // The call fails wherever it is made: nothing to pass.
    EXPECT_TRUE(sphere_centres("p[1] = 1; p[2] = 2; my_model = hfSphere(x, p, 1);").empty());
}

TEST(ConstantArrayArguments, AProgramWithoutATapeHasNone) {
    std::shared_ptr<const CheckedProgram> program;
    const auto found = constant_arguments("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; i = 0;\n"
                                          "while x[1] + i < 0 loop i = i + 1; endloop;\n"
                                          "m = hfSphere(x, c, 1) - i; }\n",
                                          program);
    EXPECT_TRUE(found.empty());
}

} // namespace
} // namespace hf::tape
