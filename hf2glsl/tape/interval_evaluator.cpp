#include "hf2glsl/tape/interval_evaluator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/builtin_ops.hpp"

namespace hf::tape {

namespace {

constexpr Interval k_no_value{-k_inf, -k_inf};

/// `op`'s bounds over operands a, b (their values' bounds); `status` as the interval forms
/// report it (fail: the error hits every point, give_up: nothing known).
Interval bound(const Instruction& in, const Builtin* builtin, Interval a, Interval b,
               IntervalStatus& status) {
    switch (in.op) {
    case Op::Constant:
        return std::isnan(in.constant) ? k_unknown_interval : iv::point(in.constant);
    case Op::Neg:
        return iv::neg(a);
    case Op::Not:
        return iv::logical_not(a);
    case Op::Square:
        return iv::square(a);
    case Op::RoundHalfUp:
        return iv::round_half_up(a);
    case Op::Add:
        return iv::add(a, b);
    case Op::Sub:
        return iv::sub(a, b);
    case Op::Mul:
        return iv::mul(a, b);
    case Op::Div:
        return iv::divide(a, b, status);
    case Op::Pow:
        return iv::power(a, b, status);
    case Op::Union:
        return iv::set_union(a, b);
    case Op::Intersection:
        return iv::set_intersection(a, b);
    case Op::Subtraction:
        return iv::set_subtraction(a, b);
    case Op::Less:
        return iv::less(a, b);
    case Op::LessEqual:
        return iv::less_equal(a, b);
    case Op::Equal:
        return iv::equal(a, b);
    case Op::NotEqual:
        return iv::not_equal(a, b);
    case Op::And:
        return iv::logical_and(a, b);
    case Op::Or:
        return iv::logical_or(a, b);
    case Op::FailIf:
        if (iv::truth(a) == 1) {
            status.fail("a variable was read before it was assigned");
        }
        return iv::point(0.0);
    default:
        break;
    }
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

/// Whether `in`'s run-time error is possible for some operand values of the intervals.
bool error_possible(const Instruction& in, Interval a, Interval b) {
    switch (in.op) {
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

} // namespace

int guard_truth(std::span<const RegisterBounds> registers, std::uint32_t guard) {
    if (guard == k_none) {
        return 1;
    }
    const RegisterBounds& g = registers[guard];
    return g.no_value ? -1 : iv::truth(g.value);
}

IntervalEvaluator::IntervalEvaluator(const Tape& tape)
    : tape_(tape), registers_(tape.instructions.size()) {
    // The operations' table rows once, not per box (8% of the instructions executed on the
    // 100-sphere union, callgrind).
    for (const Instruction& in : tape.instructions) {
        steps_.push_back(
            {builtin_of(in.op), static_cast<std::uint8_t>(operand_count(in.op)), can_fail(in.op)});
    }
}

// The built-in's form bounds its CPU value, which is the register's value wherever that has one
// (the hinted expansions compute it exactly and fail where it fails), at every combination of
// operand values: the intersection stays a bound. Not where an operand has no value or the form
// fails or gives up.
void IntervalEvaluator::apply_hints(std::uint32_t i) {
    const std::vector<IntervalHint>& hints = tape_.hints;
    for (; next_hint_ < hints.size() && hints[next_hint_].result == i; ++next_hint_) {
        const IntervalHint& hint = hints[next_hint_];
        RegisterBounds& out = registers_[i];
        if (out.no_value) {
            continue;
        }
        hint_values_.clear();
        bool known = true;
        for (const HintOperand& operand : hint.operands) {
            if (operand.reg == k_none) {
                hint_values_.push_back(std::isnan(operand.constant) ? k_unknown_interval
                                                                    : iv::point(operand.constant));
            } else {
                known = known && !registers_[operand.reg].no_value;
                hint_values_.push_back(registers_[operand.reg].value);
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
        const Interval narrowed{std::max(out.value.lo, form.lo), std::min(out.value.hi, form.hi)};
        // Empty only where no point gives the register a value; the old bound says as much.
        if (narrowed.lo <= narrowed.hi) {
            out.value = narrowed;
        }
    }
}

Interval IntervalEvaluator::interval(const glm::dvec3& lo, const glm::dvec3& hi) {
    all_failed_ = false;
    next_hint_ = 0;
    static const RegisterBounds k_zero{iv::point(0.0)};
    const auto reg = [&](std::uint32_t r) -> const RegisterBounds& {
        return r == k_none ? k_zero : registers_[r];
    };
    for (std::size_t i = 0; i < tape_.instructions.size(); ++i) {
        const Instruction& in = tape_.instructions[i];
        const Step& step = steps_[i];
        RegisterBounds out;
        const RegisterBounds& a = reg(in.a);
        const RegisterBounds& b = reg(in.b);
        switch (in.op) {
        case Op::X:
            out.value = {lo.x, hi.x};
            break;
        case Op::Y:
            out.value = {lo.y, hi.y};
            break;
        case Op::Z:
            out.value = {lo.z, hi.z};
            break;
        case Op::Select: {
            const RegisterBounds& c = reg(in.c);
            const int truth = a.no_value ? -1 : iv::truth(a.value);
            if (a.no_value) {
                out.no_value = true;
            } else if (truth == 1 || c.no_value) {
                out = b;
            } else if (truth == 0 || b.no_value) {
                out = c;
            } else {
                out.value = iv::hull(b.value, c.value);
            }
            out.may_err = false;
            out.may_fail = false;
            out.surely_fails = false;
            break;
        }
        default: {
            const int operands = step.operands;
            const bool reads_no_value =
                (operands >= 1 && a.no_value) || (operands >= 2 && b.no_value);
            IntervalStatus status;
            if (!reads_no_value) {
                out.value = bound(in, step.builtin, a.value, b.value, status);
            }
            out.no_value = reads_no_value || status.all_failed;
            if (status.gave_up) {
                out.value = k_unknown_interval;
            }
            if (step.can_fail) {
                const int guard = guard_truth(registers_, in.guard);
                out.may_err =
                    reads_no_value || status.all_failed || error_possible(in, a.value, b.value);
                out.may_fail = out.may_err && guard != 0;
                out.surely_fails = guard == 1 && !reads_no_value && status.all_failed;
            }
        }
        }
        if (out.no_value) {
            out.value = k_no_value;
        } else if (std::isnan(out.value.lo) || std::isnan(out.value.hi)) {
            out.value = k_unknown_interval;
        }
        all_failed_ = all_failed_ || out.surely_fails;
        registers_[i] = out;
        apply_hints(static_cast<std::uint32_t>(i));
    }
    if (all_failed_ || registers_[tape_.field].no_value) {
        all_failed_ = true;
        return k_no_value;
    }
    return registers_[tape_.field].value;
}

} // namespace hf::tape
