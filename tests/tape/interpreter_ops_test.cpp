// The interpreter's case lists (hf2glsl/tape/interpreter_ops.hpp), made from HF_TAPE_OPS: each
// operation once in each form, only those of the groups asked for, in the interpreter's text.

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/tape/gpu_tape.hpp"
#include "hf2glsl/tape/interpreter_glsl.hpp"
#include "hf2glsl/tape/interpreter_ops.hpp"

namespace hf::test {
namespace {

using tape::Op;

struct NamedOp {
    Op op;
    const char* name;
};

constexpr NamedOp k_ops[] = {
#define HF_TAPE_NAMED(name, spelling, operands, fails) {Op::name, #name},
    HF_TAPE_OPS(HF_TAPE_NAMED)
#undef HF_TAPE_NAMED
};

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    return lines;
}

// The lines interpreter_cases should give: the ops of group 0, then of each group asked for.
std::vector<std::string> expected_cases(bool interval, std::uint32_t op_groups) {
    std::vector<std::string> lines;
    for (const std::uint32_t group : {0u, tape::k_logic_ops, tape::k_rounding_ops,
                                      tape::k_exponential_ops, tape::k_trigonometry_ops}) {
        for (const NamedOp& op : k_ops) {
            if (tape::op_group(op.op) == group && (group == 0 || (op_groups & group) != 0)) {
                lines.push_back(std::string("HF_TAPE_CASE(HF_OP_") + op.name + ") " +
                                (interval ? tape::interval_glsl(op.op) : tape::point_glsl(op.op)));
            }
        }
    }
    return lines;
}

TEST(InterpreterOps, every_operation_has_both_forms) {
    EXPECT_EQ(std::size(k_ops), 47u);
    for (const NamedOp& op : k_ops) {
        const std::string point = tape::point_glsl(op.op);
        const std::string interval = tape::interval_glsl(op.op);
        // Each sets the step's value, or fails (FailIf, whose value stays 0).
        const bool fails = op.op == Op::FailIf;
        EXPECT_NE(point.find(fails ? "hf_fail();" : "v = "), std::string::npos) << op.name;
        EXPECT_NE(interval.find(fails ? "hf_fail();" : "v = "), std::string::npos) << op.name;
        EXPECT_EQ(point.find('\n'), std::string::npos) << op.name;
        EXPECT_EQ(interval.find('\n'), std::string::npos) << op.name;
    }
    EXPECT_STREQ(tape::point_glsl(Op::Atan2), "v = hf_atan2(a, b);");
    EXPECT_STREQ(tape::interval_glsl(Op::Sqrt), "v = hf_sqrt_iv(a);");
}

TEST(InterpreterOps, cases_are_the_groups_asked_for) {
    for (const std::uint32_t groups :
         {0u, tape::k_logic_ops, tape::k_trigonometry_ops | tape::k_rounding_ops,
          tape::k_all_ops}) {
        for (const bool interval : {false, true}) {
            EXPECT_EQ(lines_of(tape::interpreter_cases(interval, groups)),
                      expected_cases(interval, groups))
                << "groups " << groups << (interval ? ", interval" : ", point");
        }
    }
    EXPECT_EQ(lines_of(tape::interpreter_cases(false, 0)).size(), 17u);
    EXPECT_EQ(lines_of(tape::interpreter_cases(true, tape::k_all_ops)).size(), 47u);
}

TEST(InterpreterOps, the_interpreter_defines_both_case_lists) {
    tape::InterpreterOptions options;
    options.op_groups = tape::k_logic_ops;
    const std::string glsl = tape::interpreter_glsl(0, options);
    for (const char* macro : {"#define HF_TAPE_POINT_CASES \\\n    HF_TAPE_CASE(HF_OP_Constant) "
                              "v = uintBitsToFloat(w.y); \\\n",
                              "#define HF_TAPE_INTERVAL_CASES \\\n    HF_TAPE_CASE(HF_OP_Constant) "
                              "v = vec2(uintBitsToFloat(w.y)); \\\n",
                              "    HF_TAPE_POINT_CASES\n", "    HF_TAPE_INTERVAL_CASES\n"}) {
        EXPECT_NE(glsl.find(macro), std::string::npos) << macro;
    }
    EXPECT_NE(glsl.find("HF_TAPE_CASE(HF_OP_Select) v = hf_truthy(a) ? b : c;"), std::string::npos);
    EXPECT_EQ(glsl.find("HF_TAPE_CASE(HF_OP_Sin)"), std::string::npos);
}

} // namespace
} // namespace hf::test
