#include "hf2glsl/tape/tape.hpp"

#include <cstdio>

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

std::string dump(const Tape& tape) {
    std::string text;
    char line[128];
    for (std::size_t i = 0; i < tape.instructions.size(); ++i) {
        const Instruction& in = tape.instructions[i];
        std::snprintf(line, sizeof line, "r%zu = %s", i, op_name(in.op));
        text += line;
        if (in.op == Op::Constant) {
            std::snprintf(line, sizeof line, " %.17g", in.constant);
            text += line;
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
    return text;
}

} // namespace hf::tape
