#include "hf2glsl/tape/interval_evaluator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/builtin_ops.hpp"

namespace hf::tape {

namespace {

constexpr Interval k_no_value{-k_inf, -k_inf};
constexpr std::uint8_t k_no_value_bit = RegisterFile::k_no_value;

/// The bounds of an operation without an inline form below: its built-in's interval form.
Interval builtin_bound(Op op, Interval a, Interval b, IntervalStatus& status) {
    const Builtin* builtin = builtin_of(op);
    const std::array<IntervalArg, 2> args{IntervalArg{a, nullptr, 0}, IntervalArg{b, nullptr, 0}};
    return builtin->interval(std::span<const IntervalArg>(args.data(), builtin->params.size()),
                             status);
}

/// Whether |v| < EPS is possible for some value of `v`.
bool may_be_zero(Interval v) { return iv::truth(v) != 1; }

/// ops::power's errors (a zero base to a power <= EPS, a negative whole power that underflows
/// to 0, a negative base to a real power) are possible for some a, b of the intervals.
bool power_may_fail(Interval a, Interval b) {
    if (may_be_zero(a) && b.lo <= k_eps) {
        return true;
    }
    if (!iv::is_point(b)) {
        return !(a.lo >= k_eps && b.lo >= 0.0);
    }
    const double e = b.lo;
    if (e - std::floor(e) >= k_eps) {
        return a.lo < 0.0;
    }
    if (e >= 0.0) {
        return false;
    }
    // |a| >= EPS here (else the first test held): the smallest |a| to the whole power |e| is the
    // smallest magnitude of the power; far from 0 no rounding takes it there.
    const double smallest = std::min(std::abs(a.lo), std::abs(a.hi));
    return !(std::pow(smallest, ops::round_half_up(-e)) > 1e-290);
}

/// Whether `op`'s run-time error is possible for some operand values of the intervals.
bool error_possible(Op op, Interval a, Interval b) {
    switch (op) {
    case Op::Sqrt:
        return a.lo < 0.0;
    case Op::Log:
    case Op::Logd:
        return !(a.lo > 0.0);
    case Op::Tan:
        return may_be_zero(iv::cos(a));
    case Op::Asin:
    case Op::Acos:
        return a.lo < -1.0 || a.hi > 1.0;
    case Op::Div:
        return may_be_zero(b);
    case Op::Pow:
        return power_may_fail(a, b);
    case Op::Mod: {
        const Interval rounded = iv::round_half_up(b);
        return rounded.lo <= 0.0 && rounded.hi >= 0.0;
    }
    case Op::FailIf:
        return iv::truth(a) != 0;
    default:
        return false;
    }
}

/// The flags of an instruction that can fail, from what its operands' flags say
/// (`reads_no_value`), what its bounds' form reported and the truth of its guard.
std::uint8_t failure_flags(Op op, Interval a, Interval b, bool reads_no_value,
                           const IntervalStatus& status, int guard) {
    const bool no_value = reads_no_value || status.all_failed;
    const bool may_err = no_value || error_possible(op, a, b);
    const bool may_fail = may_err && guard != 0;
    const bool surely_fails = guard == 1 && !reads_no_value && status.all_failed;
    return static_cast<std::uint8_t>((no_value ? RegisterFile::k_no_value : 0) |
                                     (may_err ? RegisterFile::k_may_err : 0) |
                                     (may_fail ? RegisterFile::k_may_fail : 0) |
                                     (surely_fails ? RegisterFile::k_surely_fails : 0));
}

} // namespace

int guard_truth(const RegisterFile& registers, std::uint32_t guard) {
    if (guard == k_none) {
        return 1;
    }
    return registers.no_value(guard) ? -1 : iv::truth(registers.value(guard));
}

// The constants' registers are set here once; the steps are the other instructions, with every
// missing operand pointing at a register that holds [0, 0] and every missing guard at one that
// holds [1, 1], so the loop reads operands without a test.
IntervalEvaluator::IntervalEvaluator(const Tape& tape)
    : tape_(tape), values_(tape.instructions.size() + 2, iv::point(0.0)),
      flags_(tape.instructions.size() + 2, 0) {
    const auto zero = static_cast<std::uint32_t>(tape.instructions.size());
    const std::uint32_t one = zero + 1;
    values_[one] = iv::point(1.0);
    steps_.reserve(tape.instructions.size());
    for (std::uint32_t i = 0; i < zero; ++i) {
        const Instruction& in = tape.instructions[i];
        if (in.op == Op::Constant) {
            values_[i] = std::isnan(in.constant) ? k_unknown_interval : iv::point(in.constant);
            continue;
        }
        const int operands = operand_count(in.op);
        const auto operand = [&](int k, std::uint32_t r) {
            return k < operands && r != k_none ? r : zero;
        };
        steps_.push_back({i, operand(0, in.a), operand(1, in.b), operand(2, in.c),
                          in.guard == k_none ? one : in.guard, in.op, can_fail(in.op), k_none});
    }
    // The hints are sorted by register, the steps (not yet scheduled) too.
    std::size_t step = 0;
    for (std::size_t h = 0; h < tape.hints.size(); ++h) {
        const std::uint32_t result = tape.hints[h].result;
        while (step < steps_.size() && steps_[step].out < result) {
            ++step;
        }
        if (step < steps_.size() && steps_[step].out == result && steps_[step].hint == k_none) {
            steps_[step].hint = static_cast<std::uint32_t>(h);
        }
    }
    schedule_by_operation();
}

// The loop's cost on a real tape is mostly the switch's jump, mispredicted where the operations
// change from one step to the next (a tape of one operation runs at 2 to 7 ns a step, the same
// operations mixed at random at 10.4). Any order in which every step comes after the steps it
// reads (operands and guard) computes the same registers, bit for bit: the steps are ordered by
// their depth (1 + the largest depth of what they read; the constants and the [0, 0] and [1, 1]
// registers have depth 0), and within a depth by operation, so that the steps of one depth,
// which do not read each other, come in runs of one operation.
void IntervalEvaluator::schedule_by_operation() {
    const std::size_t size = values_.size();
    const std::size_t count = steps_.size();
    std::vector<std::uint32_t> depth(size, 0);
    std::uint32_t deepest = 0;
    for (const Step& s : steps_) {
        std::uint32_t d = 0;
        for (const std::uint32_t r : {s.a, s.b, s.c, s.guard}) {
            if (r >= s.out && r < size - 2) {
                return; // not SSA (a hand-made tape): keep the order
            }
            d = std::max(d, depth[r]);
        }
        // A hint reads its arguments' registers as well.
        for (std::uint32_t h = s.hint;
             h != k_none && h < tape_.hints.size() && tape_.hints[h].result == s.out; ++h) {
            for (const HintOperand& operand : tape_.hints[h].operands) {
                if (operand.reg == k_none) {
                    continue;
                }
                if (operand.reg >= s.out) {
                    return;
                }
                d = std::max(d, depth[operand.reg]);
            }
        }
        depth[s.out] = d + 1;
        deepest = std::max(deepest, d + 1);
    }
    // Two stable counting sorts (the constructor runs per tile tape): by operation, then by
    // depth.
    const auto sorted = [&](const std::vector<Step>& from, std::size_t buckets, auto key) {
        std::vector<std::uint32_t> start(buckets + 1, 0);
        for (const Step& s : from) {
            ++start[key(s) + 1];
        }
        for (std::size_t b = 1; b <= buckets; ++b) {
            start[b] += start[b - 1];
        }
        std::vector<Step> to(count);
        for (const Step& s : from) {
            to[start[key(s)]++] = s;
        }
        return to;
    };
    const std::vector<Step> by_op =
        sorted(steps_, 256, [](const Step& s) { return static_cast<std::size_t>(s.op); });
    steps_ = sorted(by_op, deepest + 1, [&](const Step& s) { return depth[s.out]; });
}

// The built-in's form bounds its CPU value, which is the register's value wherever that has one
// (the hinted expansions compute it exactly and fail where it fails), at every combination of
// operand values: the intersection stays a bound. Not where an operand has no value or the form
// fails or gives up.
void IntervalEvaluator::apply_hints(const Step& s) {
    const std::vector<IntervalHint>& hints = tape_.hints;
    if ((flags_[s.out] & k_no_value_bit) != 0) {
        return;
    }
    for (std::size_t h = s.hint; h < hints.size() && hints[h].result == s.out; ++h) {
        const IntervalHint& hint = hints[h];
        hint_values_.clear();
        bool known = true;
        for (const HintOperand& operand : hint.operands) {
            if (operand.reg == k_none) {
                hint_values_.push_back(std::isnan(operand.constant) ? k_unknown_interval
                                                                    : iv::point(operand.constant));
            } else {
                known = known && (flags_[operand.reg] & k_no_value_bit) == 0;
                hint_values_.push_back(values_[operand.reg]);
            }
        }
        if (!known) {
            continue;
        }
        hint_args_.clear();
        std::size_t at = 0;
        for (std::size_t k = 0; k < hint.lengths.size(); ++k) {
            const auto length = static_cast<int>(hint.lengths[k]);
            hint_args_.push_back(hint.builtin->params[k].kind == ArgKind::Real
                                     ? IntervalArg{hint_values_[at], nullptr, 0}
                                     : IntervalArg{{0.0, 0.0}, hint_values_.data() + at, length});
            at += hint.lengths[k];
        }
        IntervalStatus status;
        const Interval form = hint.builtin->interval(hint_args_, status);
        if (status.failed() || std::isnan(form.lo) || std::isnan(form.hi)) {
            continue;
        }
        Interval& out = values_[s.out];
        const Interval narrowed{std::max(out.lo, form.lo), std::min(out.hi, form.hi)};
        // Empty only where no point gives the register a value; the old bound says as much.
        if (narrowed.lo <= narrowed.hi) {
            out = narrowed;
        }
    }
}

// One switch over the operations with the iv:: forms inline (interval.hpp), the flags'
// bookkeeping only for the operations that can fail. The bounds and flags are those of the
// former loop through RegisterBounds and the built-ins' function pointers, bit for bit.
Interval IntervalEvaluator::interval(const glm::dvec3& lo, const glm::dvec3& hi) {
    Interval* const v = values_.data();
    std::uint8_t* const f = flags_.data();
    const RegisterFile file = registers();
    std::uint8_t any = 0;
    for (const Step& s : steps_) {
        const Interval a = v[s.a];
        const Interval b = v[s.b];
        // An operation reading a register without a value has none; its bounds are computed
        // anyway (no form has side effects) and replaced below.
        const auto reads_no_value = static_cast<std::uint8_t>((f[s.a] | f[s.b]) & k_no_value_bit);
        std::uint8_t flags = reads_no_value;
        IntervalStatus status;
        Interval out;
        switch (s.op) {
        case Op::X:
            out = {lo.x, hi.x};
            break;
        case Op::Y:
            out = {lo.y, hi.y};
            break;
        case Op::Z:
            out = {lo.z, hi.z};
            break;
        case Op::Neg:
            out = iv::neg(a);
            break;
        case Op::Not:
            out = iv::logical_not(a);
            break;
        case Op::Square:
            out = iv::square(a);
            break;
        case Op::Sqrt:
            out = iv::sqrt(a, status);
            break;
        case Op::Abs:
            out = iv::abs(a);
            break;
        case Op::Exp:
            out = iv::exp(a);
            break;
        case Op::Sin:
            out = iv::sin(a);
            break;
        case Op::Cos:
            out = iv::cos(a);
            break;
        case Op::RoundHalfUp:
            out = iv::round_half_up(a);
            break;
        case Op::Add:
            out = iv::add(a, b);
            break;
        case Op::Sub:
            out = iv::sub(a, b);
            break;
        case Op::Mul:
            out = iv::mul(a, b);
            break;
        case Op::Div:
            out = iv::divide(a, b, status);
            break;
        case Op::Pow:
            out = iv::power(a, b, status);
            break;
        case Op::Min:
            out = iv::min(a, b);
            break;
        case Op::Max:
            out = iv::max(a, b);
            break;
        case Op::Union:
            out = iv::set_union(a, b);
            break;
        case Op::Intersection:
            out = iv::set_intersection(a, b);
            break;
        case Op::Subtraction:
            out = iv::set_subtraction(a, b);
            break;
        case Op::Less:
            out = iv::less(a, b);
            break;
        case Op::LessEqual:
            out = iv::less_equal(a, b);
            break;
        case Op::Equal:
            out = iv::equal(a, b);
            break;
        case Op::NotEqual:
            out = iv::not_equal(a, b);
            break;
        case Op::And:
            out = iv::logical_and(a, b);
            break;
        case Op::Or:
            out = iv::logical_or(a, b);
            break;
        case Op::FailIf:
            if (iv::truth(a) == 1) {
                status.fail("a variable was read before it was assigned");
            }
            out = iv::point(0.0);
            break;
        case Op::Select: {
            // The operand the condition takes (or the only one with a value), its bounds and
            // whether it has none; both: their hull. A Select never fails.
            const std::uint8_t fa = f[s.a];
            const std::uint8_t fb = f[s.b] & k_no_value_bit;
            const std::uint8_t fc = f[s.c] & k_no_value_bit;
            const int truth = (fa & k_no_value_bit) != 0 ? -1 : iv::truth(a);
            if ((fa & k_no_value_bit) != 0) {
                out = k_no_value;
                flags = k_no_value_bit;
            } else if (truth == 1 || fc != 0) {
                out = b;
                flags = fb;
            } else if (truth == 0 || fb != 0) {
                out = v[s.c];
                flags = fc;
            } else {
                out = iv::hull(b, v[s.c]);
                flags = 0;
            }
            v[s.out] = out;
            f[s.out] = flags;
            if (s.hint != k_none) [[unlikely]] {
                apply_hints(s);
            }
            continue;
        }
        default:
            out = builtin_bound(s.op, a, b, status);
            break;
        }
        if (status.gave_up) [[unlikely]] {
            out = k_unknown_interval;
        }
        if (s.can_fail) [[unlikely]] {
            flags =
                failure_flags(s.op, a, b, reads_no_value != 0, status, guard_truth(file, s.guard));
            any |= flags;
        } else if (status.all_failed) [[unlikely]] {
            flags = k_no_value_bit;
        }
        if (flags & k_no_value_bit) {
            out = k_no_value;
        } else if (std::isnan(out.lo) || std::isnan(out.hi)) [[unlikely]] {
            out = k_unknown_interval;
        }
        v[s.out] = out;
        f[s.out] = flags;
        if (s.hint != k_none) [[unlikely]] {
            apply_hints(s);
        }
    }
    all_failed_ = (any & RegisterFile::k_surely_fails) != 0;
    if (all_failed_ || (f[tape_.field] & k_no_value_bit) != 0) {
        all_failed_ = true;
        return k_no_value;
    }
    return v[tape_.field];
}

} // namespace hf::tape
