#include "hf2glsl/tape/gpu_tape.hpp"

#include <bit>

#include "hf2glsl/tape/register_allocation.hpp"

namespace hf::tape {

namespace {

constexpr std::uint32_t k_no_guard = 255;

/// glsl/tape/tape_buffer.glsl's header: instruction count, field slot, number of s, index of
/// instruction 0 in the code (after the s slots, two a pair).
constexpr std::size_t k_header_words = 4;

std::uint32_t first_word(Op op, std::uint32_t slot, std::uint32_t guard) {
    return static_cast<std::uint32_t>(op) | slot << 8 | guard << 16;
}

/// Index in `words` (a GpuTape's words, maybe with more code after them) of instruction 0.
std::size_t code_start(const std::vector<std::uint32_t>& words) {
    return k_header_words + 2 * static_cast<std::size_t>(words[3]);
}

} // namespace

std::uint32_t op_group(Op op) {
    switch (op) {
    case Op::Constant:
    case Op::X:
    case Op::Y:
    case Op::Z:
    case Op::Neg:
    case Op::Square:
    case Op::Sqrt:
    case Op::Abs:
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Div:
    case Op::Min:
    case Op::Max:
    case Op::Union:
    case Op::Intersection:
    case Op::Subtraction:
        return 0;
    case Op::Not:
    case Op::Sign:
    case Op::Less:
    case Op::LessEqual:
    case Op::Equal:
    case Op::NotEqual:
    case Op::And:
    case Op::Or:
    case Op::Select:
    case Op::FailIf:
        return k_logic_ops;
    case Op::Ceil:
    case Op::Floor:
    case Op::Int:
    case Op::Frac:
    case Op::RoundHalfUp:
    case Op::Mod:
        return k_rounding_ops;
    case Op::Exp:
    case Op::Log:
    case Op::Logd:
    case Op::Sinh:
    case Op::Cosh:
    case Op::Tanh:
    case Op::Pow:
        return k_exponential_ops;
    case Op::Sin:
    case Op::Cos:
    case Op::Tan:
    case Op::Asin:
    case Op::Acos:
    case Op::Atan:
    case Op::Atan2:
        return k_trigonometry_ops;
    }
    return k_all_ops;
}

std::optional<GpuTape> encode_for_gpu(const Tape& tape, std::string& error, int registers) {
    if (registers < 8 || registers > 128 ||
        !std::has_single_bit(static_cast<unsigned>(registers))) {
        error = "the interpreter's register file must be a power of two from 8 to 128";
        return std::nullopt;
    }
    const std::optional<RegisterAllocation> allocation = allocate_registers(tape, registers, error);
    if (!allocation) {
        return std::nullopt;
    }
    const auto slot = [&](std::uint32_t r) { return r == k_none ? 0u : allocation->slots[r]; };
    const std::size_t n = tape.instructions.size();
    const std::size_t padded = (n + k_gpu_tape_pad - 1) / k_gpu_tape_pad * k_gpu_tape_pad;
    const std::size_t s_count = tape.attributes.size();
    const std::size_t first = (s_count + 1) / 2;

    GpuTape out;
    out.instructions = static_cast<std::uint32_t>(padded);
    out.slots_used = allocation->slots_used;
    out.words = {out.instructions, slot(tape.field), static_cast<std::uint32_t>(s_count),
                 static_cast<std::uint32_t>(first)};
    for (std::size_t k = 0; k < 2 * first; ++k) {
        out.words.push_back(k < s_count ? slot(tape.attributes[k]) : 0u);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Instruction& in = tape.instructions[i];
        out.op_groups |= op_group(in.op);
        const std::uint32_t guard = in.guard == k_none ? k_no_guard : slot(in.guard);
        out.words.push_back(first_word(in.op, allocation->slots[i], guard));
        const int operands = operand_count(in.op);
        out.words.push_back(in.op == Op::Constant
                                ? std::bit_cast<std::uint32_t>(static_cast<float>(in.constant))
                                : slot(operands > 0 ? in.a : k_none) |
                                      slot(operands > 1 ? in.b : k_none) << 8 |
                                      slot(operands > 2 ? in.c : k_none) << 16);
    }
    for (std::size_t i = n; i < padded; ++i) {
        out.words.push_back(first_word(Op::Constant, allocation->scratch, k_no_guard));
        out.words.push_back(0u);
    }
    return out;
}

void GpuTapeEntry::append_to(std::vector<std::uint32_t>& table) const {
    table.insert(table.end(), {first, instructions, field_slot, 0u});
}

GpuTapeEntry whole_tape_entry(const GpuTape& whole) {
    return {0u, whole.instructions, whole.words[1]};
}

std::optional<GpuTapeEntry> append_tape_code(const Tape& tape, std::vector<std::uint32_t>& buffer,
                                             std::string& error, int registers) {
    const std::optional<GpuTape> own = encode_for_gpu(tape, error, registers);
    if (!own) {
        return std::nullopt;
    }
    const GpuTapeEntry entry{static_cast<std::uint32_t>((buffer.size() - code_start(buffer)) / 2),
                             own->instructions, own->words[1]};
    buffer.insert(buffer.end(),
                  own->words.begin() + static_cast<std::ptrdiff_t>(code_start(own->words)),
                  own->words.end());
    return entry;
}

} // namespace hf::tape
