#include "hf2glsl/tape/register_allocation.hpp"

#include <algorithm>
#include <array>

namespace hf::tape {

namespace {

// The registers instruction `in` reads: its operands and its guard (k_none where unused).
std::array<std::uint32_t, 4> reads(const Instruction& in) {
    const int count = operand_count(in.op);
    return {count > 0 ? in.a : k_none, count > 1 ? in.b : k_none, count > 2 ? in.c : k_none,
            in.guard};
}

} // namespace

std::optional<RegisterAllocation> allocate_registers(const Tape& tape, int registers,
                                                     std::string& error) {
    const std::size_t n = tape.instructions.size();
    constexpr std::size_t k_never = static_cast<std::size_t>(-1);
    // last_use[r]: the last instruction that reads r; n for the registers read after the tape.
    std::vector<std::size_t> last_use(n, k_never);
    for (std::size_t i = 0; i < n; ++i) {
        for (const std::uint32_t r : reads(tape.instructions[i])) {
            if (r == k_none) {
                continue;
            }
            if (r >= i) {
                error = "instruction " + std::to_string(i) + " reads register " +
                        std::to_string(r) + ", which is not defined before it";
                return std::nullopt;
            }
            last_use[r] = i;
        }
    }
    if (tape.field >= n) {
        error = "the tape's field is not one of its registers";
        return std::nullopt;
    }
    last_use[tape.field] = n;
    for (const std::uint32_t r : tape.attributes) {
        if (r >= n) {
            error = "an attribute of the tape is not one of its registers";
            return std::nullopt;
        }
        last_use[r] = n;
    }

    RegisterAllocation out;
    out.slots.assign(n, 0);
    std::vector<bool> busy(static_cast<std::size_t>(registers), false);
    const auto take = [&]() -> std::optional<std::uint32_t> {
        for (std::size_t s = 0; s < busy.size(); ++s) {
            if (!busy[s]) {
                busy[s] = true;
                out.slots_used = std::max(out.slots_used, static_cast<int>(s) + 1);
                return static_cast<std::uint32_t>(s);
            }
        }
        return std::nullopt;
    };
    for (std::size_t i = 0; i < n; ++i) {
        for (const std::uint32_t r : reads(tape.instructions[i])) {
            if (r != k_none && last_use[r] == i) {
                busy[out.slots[r]] = false;
            }
        }
        const std::optional<std::uint32_t> slot = take();
        if (!slot) {
            error = "the tape needs more than " + std::to_string(registers) +
                    " registers (at instruction " + std::to_string(i) + ")";
            return std::nullopt;
        }
        out.slots[i] = *slot;
        if (last_use[i] == k_never) {
            busy[*slot] = false; // a value nothing reads: the slot is free again at once
        }
    }
    const std::optional<std::uint32_t> scratch = take();
    if (!scratch) {
        error = "the tape needs more than " + std::to_string(registers) +
                " registers (no slot is left for padding)";
        return std::nullopt;
    }
    out.scratch = *scratch;
    return out;
}

} // namespace hf::tape
