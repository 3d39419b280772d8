#include "hf2glsl/tape/tape.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "hf2glsl/builtins.hpp"

namespace hf::tape {

namespace {

struct OpRow {
    const char* spelling;
    int operands;
    bool fails;
};

constexpr OpRow k_ops[] = {
#define HF_TAPE_ROW(name, spelling, operands, fails) {spelling, operands, fails},
    HF_TAPE_OPS(HF_TAPE_ROW)
#undef HF_TAPE_ROW
};

const OpRow& row(Op op) { return k_ops[static_cast<std::size_t>(op)]; }

} // namespace

int operand_count(Op op) { return row(op).operands; }

bool can_fail(Op op) { return row(op).fails; }

const char* op_name(Op op) { return row(op).spelling; }

namespace {

/// The shortest of %.15g to %.17g that reads back as `value` (0.6, not 0.59999999999999998).
std::string shortest(double value) {
    char text[40];
    for (int digits = 15; digits < 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) {
            return text;
        }
    }
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

} // namespace

std::string dump(const Tape& tape) {
    std::string text;
    char line[128];
    for (std::size_t i = 0; i < tape.instructions.size(); ++i) {
        const Instruction& in = tape.instructions[i];
        std::snprintf(line, sizeof line, "r%zu = %s", i, op_name(in.op));
        text += line;
        if (in.op == Op::Constant) {
            text += " " + shortest(in.constant);
        }
        const std::uint32_t operands[3] = {in.a, in.b, in.c};
        for (int k = 0; k < operand_count(in.op); ++k) {
            std::snprintf(line, sizeof line, " r%u", operands[k]);
            text += line;
        }
        if (in.guard != k_none) {
            std::snprintf(line, sizeof line, " if r%u", in.guard);
            text += line;
        }
        text += '\n';
    }
    std::snprintf(line, sizeof line, "field r%u\n", tape.field);
    text += line;
    for (std::size_t k = 0; k < tape.attributes.size(); ++k) {
        std::snprintf(line, sizeof line, "s[%zu] r%u\n", k + 1, tape.attributes[k]);
        text += line;
    }
    for (const IntervalHint& hint : tape.hints) {
        std::snprintf(line, sizeof line, "hint r%u = ", hint.result);
        text += line;
        text += hint.builtin ? std::string(hint.builtin->display_name) : std::string("?");
        text += '(';
        std::size_t at = 0;
        for (std::size_t p = 0; p < hint.lengths.size(); ++p) {
            text += p == 0 ? "" : ", ";
            const bool array = hint.builtin && p < hint.builtin->params.size() &&
                               hint.builtin->params[p].kind != ArgKind::Real;
            text += array ? "[" : "";
            for (std::uint32_t k = 0; k < hint.lengths[p] && at < hint.operands.size(); ++k, ++at) {
                const HintOperand& operand = hint.operands[at];
                text += k == 0 ? "" : " ";
                if (operand.reg != k_none) {
                    text += "r" + std::to_string(operand.reg);
                } else {
                    text += shortest(operand.constant);
                }
            }
            text += array ? "]" : "";
        }
        text += ")\n";
    }
    return text;
}

} // namespace hf::tape
