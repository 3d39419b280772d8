#include "hf2glsl/tape/tape_builder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"

namespace hf::tape {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// Whether an instruction that can fail still can with its constant operands: a division or
// modulo by a constant that is not zero, a power with a constant whole exponent >= 1 never do.
bool may_fail(const Instruction& in, const std::vector<Instruction>& all) {
    if (!can_fail(in.op)) {
        return false;
    }
    if (in.b == k_none || all[in.b].op != Op::Constant) {
        return true;
    }
    const double b = all[in.b].constant;
    switch (in.op) {
    case Op::Div:
        return !(std::abs(b) >= k_eps);
    case Op::Mod:
        return !(ops::round_half_up(b) != 0.0);
    case Op::Pow:
        return !(b >= 1.0 && b - std::floor(b) < k_eps);
    default:
        return true;
    }
}

} // namespace

std::size_t TapeBuilder::KeyHash::operator()(const Key& k) const {
    std::size_t h = static_cast<std::size_t>(k.op);
    for (const std::uint64_t part : {std::uint64_t{k.a}, std::uint64_t{k.b}, std::uint64_t{k.c},
                                     std::uint64_t{k.guard}, k.bits}) {
        h ^= part + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
}

TapeBuilder::TapeBuilder() { never_ = constant(0.0); }

Reg TapeBuilder::add(const Instruction& in) {
    const Key key{in.op, in.a, in.b, in.c, in.guard, std::bit_cast<std::uint64_t>(in.constant)};
    const auto [it, inserted] = index_.try_emplace(key, static_cast<Reg>(instructions_.size()));
    if (inserted) {
        instructions_.push_back(in);
    }
    return it->second;
}

Reg TapeBuilder::constant(double value) {
    Instruction in;
    in.constant = value;
    return add(in);
}

Reg TapeBuilder::emit(Op op, Reg a, Reg b, Reg c) {
    return fold(op, a, b, c, can_fail(op) ? guard_ : k_none);
}

Reg TapeBuilder::emit_unchecked(Op op, Reg a, Reg b) { return fold(op, a, b, k_none, never_); }

void TapeBuilder::fail() { emit(Op::FailIf, constant(1.0)); }

Reg TapeBuilder::fold(Op op, Reg a, Reg b, Reg c, Reg guard) {
    if (dead_) {
        return constant(k_nan);
    }
    const Reg operands[3] = {a, b, c};
    const int count = operand_count(op);
    bool constants = count > 0;
    double values[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < count; ++k) {
        constants = constants && is_constant(operands[k]);
        values[k] = instructions_[operands[k]].constant;
    }
    // a + b and a * b are b + a and b * a bit for bit: one order, so that both share one
    // instruction.
    if ((op == Op::Add || op == Op::Mul || op == Op::And || op == Op::Or) && b < a) {
        std::swap(a, b);
        std::swap(values[0], values[1]);
    }
    Instruction in{op, a, b, c, guard, 0.0};
    if (constants) {
        const char* error = nullptr;
        const double result = apply(op, 0.0, values[0], values[1], values[2], error);
        if (error == nullptr || guard == never_) {
            return constant(result);
        }
        // Fails wherever this path is taken: kept as an instruction, so that the tape fails.
        dead_ = true;
        return add(in);
    }
    // Identities that hold bit for bit (x - (+0), x * 1, x / 1), so that folding a centre at
    // the origin or a unit scale changes no value.
    const auto is = [&](Reg r, double v) {
        return is_constant(r) &&
               std::bit_cast<std::uint64_t>(value(r)) == std::bit_cast<std::uint64_t>(v);
    };
    if ((op == Op::Sub && is(b, 0.0)) || ((op == Op::Mul || op == Op::Div) && is(b, 1.0))) {
        return a;
    }
    if (op == Op::Mul && is(a, 1.0)) {
        return b;
    }
    if (op == Op::Select) {
        if (is_constant(a)) {
            return ops::truthy(value(a)) ? b : c;
        }
        if (b == c) {
            return b;
        }
    }
    if (guard != k_none) {
        // The same operation failing everywhere already fails wherever this one would.
        const Key key{op, a, b, c, k_none, 0};
        if (const auto it = index_.find(key); it != index_.end()) {
            return it->second;
        }
    }
    return add(in);
}

Tape TapeBuilder::finish(Reg field, const std::vector<Reg>& attributes) const {
    const std::size_t n = instructions_.size();
    std::vector<char> live(n, 0);
    live[field] = 1;
    for (const Reg r : attributes) {
        live[r] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Instruction& in = instructions_[i];
        if (in.guard != never_ && may_fail(in, instructions_)) {
            live[i] = 1;
        }
    }
    for (std::size_t i = n; i-- > 0;) {
        if (!live[i]) {
            continue;
        }
        const Instruction& in = instructions_[i];
        for (const Reg r : {in.a, in.b, in.c, in.guard}) {
            if (r != k_none) {
                live[r] = 1;
            }
        }
    }
    std::vector<Reg> renumbered(n, k_none);
    Tape tape;
    const auto map = [&](Reg r) { return r == k_none ? k_none : renumbered[r]; };
    for (std::size_t i = 0; i < n; ++i) {
        if (!live[i]) {
            continue;
        }
        Instruction in = instructions_[i];
        in.a = map(in.a);
        in.b = map(in.b);
        in.c = map(in.c);
        in.guard = map(in.guard);
        renumbered[i] = static_cast<Reg>(tape.instructions.size());
        tape.instructions.push_back(in);
    }
    tape.field = renumbered[field];
    for (const Reg r : attributes) {
        tape.attributes.push_back(renumbered[r]);
    }
    // A hint whose operand no output needs goes (keeping the operand would lengthen the tape).
    for (const IntervalHint& hint : hints_) {
        IntervalHint kept = hint;
        bool stays = live[hint.result] != 0;
        kept.result = renumbered[hint.result];
        for (HintOperand& operand : kept.operands) {
            if (operand.reg != k_none) {
                stays = stays && live[operand.reg] != 0;
                operand.reg = renumbered[operand.reg];
            }
        }
        if (stays) {
            tape.hints.push_back(std::move(kept));
        }
    }
    std::stable_sort(
        tape.hints.begin(), tape.hints.end(),
        [](const IntervalHint& x, const IntervalHint& y) { return x.result < y.result; });
    // The same call twice shares its registers: one hint.
    tape.hints.erase(std::unique(tape.hints.begin(), tape.hints.end()), tape.hints.end());
    return tape;
}

} // namespace hf::tape
