#include "hf2glsl/tape/simplify.hpp"

namespace hf::tape {

namespace {

// Replacements that are no register of the original: the constants the result starts with.
constexpr std::uint32_t k_minus_one = 0xFFFFFFF0u;
constexpr std::uint32_t k_plus_one = 0xFFFFFFF1u;

bool is_constant(std::uint32_t r) { return r == k_minus_one || r == k_plus_one; }

/// operand_count of each operation, inline in the loops.
constexpr std::uint8_t k_operand_counts[] = {
#define HF_TAPE_OPERANDS(name, spelling, operands, fails) operands,
    HF_TAPE_OPS(HF_TAPE_OPERANDS)
#undef HF_TAPE_OPERANDS
};

int operands_of(Op op) { return k_operand_counts[static_cast<std::size_t>(op)]; }

// An instruction whose error is possible keeps a guard that is not surely true, even a surely
// false one (it may stay for its value: without the guard its error would count).
bool keeps_guard(const RegisterFile& regs, std::uint32_t i, std::uint32_t guard) {
    return regs[i].may_err && guard != k_none && guard_truth(regs, guard) != 1;
}

} // namespace

Simplifier::Simplifier(const Tape& tape)
    : tape_(tape), evaluator_(tape), uses_(tape.instructions.size()),
      replacement_(tape.instructions.size()), stays_(tape.instructions.size()),
      renumbered_(tape.instructions.size()) {
    result_.instructions.reserve(tape.instructions.size() + 2);
}

void Simplifier::use(std::uint32_t r, Use how) {
    Use& u = uses_[r];
    u = u == Use::None || u == how ? how : Use::Value;
}

void Simplifier::decide(std::uint32_t i) {
    const Instruction& in = tape_.instructions[i];
    const RegisterFile regs = evaluator_.registers();
    const Use how = uses_[i];
    const bool sign = how == Use::Sign || how == Use::SignPositive;
    // In a sign use: the value is surely outside (< 0; <= 0 for SignPositive) or inside.
    const auto negative = [](Interval v, Use h) {
        return h == Use::Sign ? v.hi < 0.0 : v.hi <= 0.0;
    };
    const auto positive = [](Interval v, Use h) {
        return h == Use::Sign ? v.lo >= 0.0 : v.lo > 0.0;
    };
    const Use flipped = how == Use::Sign ? Use::SignPositive : Use::Sign;
    const Interval a = in.a == k_none ? Interval{} : regs[in.a].value;
    const Interval b = in.b == k_none ? Interval{} : regs[in.b].value;
    const auto replace = [&](std::uint32_t r) {
        replacement_[i] = r;
        if (is_constant(r)) {
            minus_one_ = minus_one_ || r == k_minus_one;
            plus_one_ = plus_one_ || r == k_plus_one;
        } else {
            use(r, how);
        }
    };

    replacement_[i] = i;
    if (sign && negative(regs[i].value, how)) {
        replace(k_minus_one);
    } else if (sign && positive(regs[i].value, how)) {
        replace(k_plus_one);
    } else if (in.op == Op::Select) {
        const int truth = regs[in.a].no_value ? -1 : iv::truth(regs[in.a].value);
        if (truth == 1 || regs[in.c].no_value) {
            replace(in.b);
        } else if (truth == 0 || regs[in.b].no_value) {
            replace(in.c);
        }
    } else if (sign && (in.op == Op::Union || in.op == Op::Max)) {
        if (negative(b, how)) {
            replace(in.a);
        } else if (negative(a, how)) {
            replace(in.b);
        } else if (positive(a, how) || positive(b, how)) {
            replace(k_plus_one);
        }
    } else if (sign && (in.op == Op::Intersection || in.op == Op::Min)) {
        if (positive(b, how)) {
            replace(in.a);
        } else if (positive(a, how)) {
            replace(in.b);
        } else if (negative(a, how) || negative(b, how)) {
            replace(k_minus_one);
        }
    } else if (sign && in.op == Op::Subtraction) {
        // a \ b has the sign of min(a, -b); -b >= 0 is b <= 0, -b > 0 is b < 0.
        if (negative(b, flipped)) {
            replace(in.a);
        } else if (negative(a, how) || positive(b, flipped)) {
            replace(k_minus_one);
        }
    } else if (in.op == Op::Max && !sign) {
        if (a.lo > b.hi) {
            replace(in.a);
        } else if (b.lo > a.hi) {
            replace(in.b);
        }
    } else if (in.op == Op::Min && !sign) {
        if (a.hi < b.lo) {
            replace(in.a);
        } else if (b.hi < a.lo) {
            replace(in.b);
        }
    }

    stays_[i] = replacement_[i] == i || regs[i].may_fail;
    if (!stays_[i]) {
        return;
    }
    // Only the operations whose sign is their operands' signs pass a sign use on; an
    // instruction that stays for its failure only reads values.
    const bool passes_sign = sign && replacement_[i] == i;
    const auto read = [&](std::uint32_t r, Use h) { use(r, passes_sign ? h : Use::Value); };
    switch (in.op) {
    case Op::Union:
    case Op::Intersection:
    case Op::Max:
    case Op::Min:
        read(in.a, how);
        read(in.b, how);
        break;
    case Op::Subtraction:
        read(in.a, how);
        read(in.b, flipped);
        break;
    case Op::Neg:
        read(in.a, flipped);
        break;
    case Op::Select:
        use(in.a, Use::Value);
        read(in.b, how);
        read(in.c, how);
        break;
    default: {
        const std::uint32_t operands[3] = {in.a, in.b, in.c};
        for (int k = 0; k < operands_of(in.op); ++k) {
            use(operands[k], Use::Value);
        }
    }
    }
    if (keeps_guard(regs, i, in.guard)) {
        use(in.guard, Use::Value);
    }
}

void Simplifier::keep_hints() {
    result_.hints.clear();
    for (const IntervalHint& hint : tape_.hints) {
        if (!stays_[hint.result] || replacement_[hint.result] != hint.result) {
            continue;
        }
        // The result may hold only its sign now (a sign use): the hint's bound still has its
        // sign. An operand must hold its value (a sign use may have replaced parts of it).
        IntervalHint kept = hint;
        kept.result = renumbered_[hint.result];
        bool stays = true;
        for (HintOperand& operand : kept.operands) {
            if (operand.reg == k_none) {
                continue;
            }
            const Use how = uses_[operand.reg];
            const std::uint32_t to = replacement_[operand.reg];
            stays =
                stays && (how == Use::Value || how == Use::None) && !is_constant(to) && stays_[to];
            if (!stays) {
                break;
            }
            operand.reg = renumbered_[to];
        }
        if (stays) {
            result_.hints.push_back(std::move(kept));
        }
    }
    // Renumbering keeps the order of the registers, so the hints stay sorted.
}

const Tape& Simplifier::simplify(const glm::dvec3& lo, const glm::dvec3& hi) {
    evaluator_.interval(lo, hi);
    result_.instructions.clear();
    result_.attributes.clear();
    kept_ = 0;
    if (evaluator_.all_failed()) {
        result_.instructions.push_back({Op::Constant, k_none, k_none, k_none, k_none, -1.0});
        result_.field = 0;
        result_.hints.clear();
        return result_;
    }
    const RegisterFile regs = evaluator_.registers();
    const std::size_t n = tape_.instructions.size();
    std::fill(uses_.begin(), uses_.end(), Use::None);
    minus_one_ = false;
    plus_one_ = false;
    use(tape_.field, Use::Sign);
    // The common case inline: an instruction read for its value (or unread, staying for its
    // failure) whose operation has no rule of a value use stays and reads its operands as
    // values; decide() the rest.
    const Instruction* const code = tape_.instructions.data();
    Use* const uses = uses_.data();
    std::uint32_t* const replacement = replacement_.data();
    char* const stays = stays_.data();
    for (std::size_t k = n; k-- > 0;) {
        const auto i = static_cast<std::uint32_t>(k);
        replacement[i] = i;
        stays[i] = 0;
        const Use how = uses[i];
        if (how == Use::None && !regs.may_fail(i)) {
            continue;
        }
        const Instruction& in = code[i];
        if ((how == Use::Value || how == Use::None) && in.op != Op::Select && in.op != Op::Max &&
            in.op != Op::Min) {
            stays[i] = 1;
            const std::uint32_t operands[3] = {in.a, in.b, in.c};
            for (int j = 0; j < operands_of(in.op); ++j) {
                uses[operands[j]] = Use::Value;
            }
            if (keeps_guard(regs, i, in.guard)) {
                uses[in.guard] = Use::Value;
            }
        } else {
            decide(i);
        }
    }

    // A constant that replaces a register with a use is read by what stays (replace() notes
    // it): the constants come first, then what stays, in one forward pass that resolves the
    // replacements (each reads a register decided after it, a smaller one).
    std::vector<Instruction>& out = result_.instructions;
    std::uint32_t next = 0;
    const std::uint32_t minus_index = minus_one_ ? next++ : k_none;
    const std::uint32_t plus_index = plus_one_ ? next++ : k_none;
    if (minus_one_) {
        out.push_back({Op::Constant, k_none, k_none, k_none, k_none, -1.0});
    }
    if (plus_one_) {
        out.push_back({Op::Constant, k_none, k_none, k_none, k_none, 1.0});
    }
    std::uint32_t* const renumbered = renumbered_.data();
    const auto renumber = [&](std::uint32_t r) {
        const std::uint32_t to = r == k_none ? k_none : replacement[r];
        return to == k_none        ? k_none
               : to == k_minus_one ? minus_index
               : to == k_plus_one  ? plus_index
                                   : renumbered[to];
    };
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t r = replacement[i];
        if (r != i && !is_constant(r)) {
            replacement[i] = replacement[r];
        }
        if (!stays[i]) {
            continue;
        }
        Instruction in = code[i];
        const int operands = operands_of(in.op);
        in.a = operands >= 1 ? renumber(in.a) : k_none;
        in.b = operands >= 2 ? renumber(in.b) : k_none;
        in.c = operands >= 3 ? renumber(in.c) : k_none;
        in.guard = keeps_guard(regs, i, in.guard) ? renumber(in.guard) : k_none;
        renumbered[i] = next++;
        out.push_back(in);
    }
    kept_ = out.size() - (minus_one_ ? 1 : 0) - (plus_one_ ? 1 : 0);
    result_.field = renumber(tape_.field);
    keep_hints();
    return result_;
}

Tape simplify(const Tape& tape, const glm::dvec3& lo, const glm::dvec3& hi) {
    Simplifier simplifier(tape);
    return simplifier.simplify(lo, hi);
}

} // namespace hf::tape
