#include "hf2glsl/tape/lower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// The values of one object's frame as registers, with an "assigned" register per scalar and
// element (constant 1 or 0, or point-dependent after an `if`).
struct TraceFrame {
    std::vector<Reg> scalars;
    std::vector<Reg> scalar_assigned;
    std::vector<std::vector<Reg>> arrays;
    std::vector<std::vector<Reg>> element_assigned;
};

// The section 1 built-ins are tape operations.
const std::unordered_map<std::string_view, Op>& direct_ops() {
    static const std::unordered_map<std::string_view, Op> ops{
        {"sqrt", Op::Sqrt},   {"exp", Op::Exp},   {"log", Op::Log},     {"logd", Op::Logd},
        {"sin", Op::Sin},     {"cos", Op::Cos},   {"tan", Op::Tan},     {"asin", Op::Asin},
        {"acos", Op::Acos},   {"atan", Op::Atan}, {"abs", Op::Abs},     {"sinh", Op::Sinh},
        {"cosh", Op::Cosh},   {"tanh", Op::Tanh}, {"sign", Op::Sign},   {"mod", Op::Mod},
        {"max", Op::Max},     {"min", Op::Min},   {"atan2", Op::Atan2}, {"ceil", Op::Ceil},
        {"floor", Op::Floor}, {"int", Op::Int},   {"frac", Op::Frac}};
    return ops;
}

// Whether a call's expansion gets an interval hint (docs/tape.md "Interval hints"): the built-in
// has an interval form and writes into no array. Not the space transformations and attributes
// (they write into arrays), nor hfConvTriangle and hfConvMesh, whose expansions divide by
// exact_divide, which differs from the CPU's quotient for divisors below 2^-60 EPS: a hint
// bounds the CPU's value.
bool has_hint(const Builtin& builtin) {
    if (builtin.interval == nullptr || builtin.group == BuiltinGroup::Transformation ||
        builtin.group == BuiltinGroup::Attribute || builtin.name == "hfconvtriangle" ||
        builtin.name == "hfconvmesh") {
        return false;
    }
    return std::none_of(builtin.params.begin(), builtin.params.end(),
                        [](const ParamSpec& p) { return p.mutated; });
}

// The tree evaluator's walk (hf2glsl/evaluator.cpp) over registers instead of numbers. A walk
// of its own rather than a third domain of Frames<Domain>: a point-dependent `if` here takes
// both branches under path conditions and merges them with Selects, and "assigned" is a value,
// neither of which the point and interval domains have.
class Tracer {
  public:
    explicit Tracer(const CheckedProgram& program) : program_(program) {
        zero_ = t_.constant(0.0);
        one_ = t_.constant(1.0);
        loop_budget_ = t_.constant(k_loop_cap);
    }

    LowerResult run(std::span<const double> params) {
        const int main = program_.main_object;
        TraceFrame frame = main_frame();
        auto& a = frame.arrays[k_slot_a];
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = t_.constant(i < params.size() ? params[i] : 0.0);
        }
        const Reg field = object(main, frame);
        if (t_.overflowed() && reason_.empty()) {
            reason_ = "the tape would have more than " + std::to_string(k_max_instructions) +
                      " instructions";
        }
        if (!reason_.empty()) {
            return {std::nullopt, reason_};
        }
        std::vector<Reg> attributes;
        if (program_.program.objects[static_cast<std::size_t>(main)].has_s) {
            attributes = frame.arrays[k_slot_s];
        }
        return {t_.finish(field, attributes), ""};
    }

    /// constant_array_arguments: the main object traced with a[] unknown, each whole-array
    /// argument's constants kept while every evaluation of its call agrees on them.
    std::map<CallArgument, std::vector<double>> find_constant_array_arguments() {
        std::map<CallArgument, std::optional<std::vector<double>>> seen;
        seen_arguments_ = &seen;
        TraceFrame frame = main_frame();
        for (Reg& a : frame.arrays[k_slot_a]) {
            a = unknown();
        }
        object(program_.main_object, frame);
        std::map<CallArgument, std::vector<double>> constant;
        if (!reason_.empty() || t_.overflowed()) {
            return constant;
        }
        for (auto& [argument, values] : seen) {
            if (values) {
                constant.emplace(argument, std::move(*values));
            }
        }
        return constant;
    }

  private:
    bool stopped() const { return t_.dead() || !reason_.empty() || t_.overflowed(); }

    // A value the lowering does not know (a[] for constant_array_arguments): the point's x, the
    // one register that is surely not a constant.
    Reg unknown() { return t_.emit(Op::X); }

    // The main object's frame, x[] the point.
    TraceFrame main_frame() {
        TraceFrame frame = make_frame(program_.main_object);
        auto& x = frame.arrays[k_slot_x];
        const Reg position[3] = {t_.emit(Op::X), t_.emit(Op::Y), t_.emit(Op::Z)};
        for (std::size_t i = 0; i < x.size() && i < 3; ++i) {
            x[i] = position[i];
        }
        return frame;
    }

    // For constant_array_arguments: what this evaluation of the call passes in its unwritten
    // whole-array arguments, against what the earlier ones passed.
    void see_array_arguments(const Expr& expr, const std::vector<ExpandArg>& args,
                             const TraceFrame& frame) {
        for (std::size_t k = 0; k < args.size(); ++k) {
            if (args[k].array == nullptr || expr.builtin->params[k].mutated) {
                continue;
            }
            const Expr& arg = *expr.operands[k];
            std::optional<std::vector<double>> values(std::in_place);
            const auto& assigned = frame.element_assigned[static_cast<std::size_t>(arg.slot)];
            for (std::size_t i = 0; i < args[k].array->size() && values; ++i) {
                const Reg r = (*args[k].array)[i];
                if (!t_.is_constant(r) || !std::isfinite(t_.value(r)) ||
                    !(t_.is_constant(assigned[i]) && t_.value(assigned[i]) == 1.0)) {
                    values.reset();
                } else {
                    values->push_back(t_.value(r));
                }
            }
            const auto [it, first] = seen_arguments_->emplace(CallArgument{&expr, k}, values);
            if (!first && it->second != values) {
                it->second.reset();
            }
        }
    }
    Reg nan() { return t_.constant(k_nan); }

    int line(std::size_t offset) const { return line_column(program_.source.text, offset).line; }

    void unsupported(const std::string& what, std::size_t offset) {
        if (reason_.empty()) {
            reason_ = what + " (line " + std::to_string(line(offset)) + ")";
        }
    }

    TraceFrame make_frame(int index) {
        const ObjectLayout& layout = program_.layouts[static_cast<std::size_t>(index)];
        TraceFrame frame;
        frame.scalars.assign(layout.scalars.size(), zero_);
        frame.scalar_assigned.assign(layout.scalars.size(), zero_);
        for (std::size_t slot = 0; slot < layout.arrays.size(); ++slot) {
            const auto length = static_cast<std::size_t>(layout.arrays[slot].length);
            frame.arrays.emplace_back(length, zero_);
            // The header arrays are complete: the checker never checks their reads.
            frame.element_assigned.emplace_back(length,
                                                slot <= std::size_t{k_slot_s} ? one_ : zero_);
        }
        return frame;
    }

    Reg object(int index, TraceFrame& frame) {
        const Object& object = program_.program.objects[static_cast<std::size_t>(index)];
        const std::size_t last = object.body.size() - 1;
        for (std::size_t i = 0; i < last; ++i) {
            statement(*object.body[i], frame);
            if (stopped()) {
                return nan();
            }
        }
        return expression(*object.body[last]->value, frame);
    }

    void statements(const std::vector<StmtPtr>& body, TraceFrame& frame) {
        for (const StmtPtr& stmt : body) {
            statement(*stmt, frame);
            if (stopped()) {
                return;
            }
        }
    }

    // Fails the path where `assigned` is false (a read before assignment).
    void require(Reg assigned) {
        if (!t_.is_constant(assigned)) {
            t_.emit(Op::FailIf, t_.emit(Op::Not, assigned));
        } else if (!ops::truthy(t_.value(assigned))) {
            t_.fail();
        }
    }

    // The 0-based element a constant index names, as Domain::index; the path fails when it is
    // out of range.
    std::size_t index(Reg position, std::size_t length, std::size_t offset) {
        if (stopped()) {
            return 0;
        }
        if (!t_.is_constant(position)) {
            unsupported("an array index that depends on the point", offset);
            return 0;
        }
        const double rounded = ops::round_half_up(t_.value(position));
        if (!(rounded >= 1 && rounded <= static_cast<double>(length))) {
            t_.fail();
            return 0;
        }
        return static_cast<std::size_t>(rounded) - 1;
    }

    void statement(const Stmt& stmt, TraceFrame& frame) {
        if (stopped()) {
            return;
        }
        const auto slot = static_cast<std::size_t>(stmt.slot);
        switch (stmt.kind) {
        case StmtKind::Assign: {
            const Reg value = expression(*stmt.value, frame);
            frame.scalars[slot] = value;
            frame.scalar_assigned[slot] = one_;
            return;
        }
        case StmtKind::AssignElement: {
            const Reg value = expression(*stmt.value, frame);
            const std::size_t i =
                stmt.has_constant_index
                    ? static_cast<std::size_t>(stmt.constant_index)
                    : index(expression(*stmt.index, frame), frame.arrays[slot].size(), stmt.offset);
            if (stopped()) {
                return;
            }
            frame.arrays[slot][i] = value;
            frame.element_assigned[slot][i] = one_;
            return;
        }
        case StmtKind::AssignList:
            for (std::size_t i = 0; i < stmt.list.size() && i < frame.arrays[slot].size(); ++i) {
                frame.arrays[slot][i] = t_.constant(stmt.list[i]);
            }
            std::fill(frame.element_assigned[slot].begin(), frame.element_assigned[slot].end(),
                      one_);
            return;
        case StmtKind::If: {
            const Reg condition = expression(*stmt.value, frame);
            if (stopped()) {
                return;
            }
            if (!t_.is_constant(condition)) {
                both_branches(stmt, condition, frame);
            } else if (ops::truthy(t_.value(condition))) {
                statements(stmt.body, frame);
            } else {
                statements(stmt.orelse, frame);
            }
            return;
        }
        case StmtKind::While:
            for (;;) {
                const Reg condition = expression(*stmt.value, frame);
                if (stopped()) {
                    return;
                }
                if (!t_.is_constant(condition)) {
                    unsupported("a while loop whose condition depends on the point", stmt.offset);
                    return;
                }
                if (!ops::truthy(t_.value(condition))) {
                    return;
                }
                if (!spend_iteration()) {
                    return;
                }
                statements(stmt.body, frame);
                if (stopped()) {
                    return;
                }
            }
        }
    }

    // One more `while` iteration from the loop budget; false when the path failed for lack of
    // it. After point-dependent branches whose loops ran differently the budget left is a
    // register: the points whose path has none left fail (guarded), and the path fails once no
    // path has any.
    bool spend_iteration() {
        if (t_.is_constant(loop_budget_) ? t_.value(loop_budget_) <= 0 : most_budget_ <= 0) {
            t_.fail();
            return false;
        }
        if (!t_.is_constant(loop_budget_)) {
            t_.emit(Op::FailIf, t_.emit(Op::LessEqual, loop_budget_, zero_));
        }
        loop_budget_ = t_.emit(Op::Sub, loop_budget_, one_);
        --most_budget_;
        return true;
    }

    // A point-dependent `if`: each branch from the same state under its path condition, then
    // a Select on the condition for every value, "assigned" flag and the loop budget that
    // differ. A branch that fails wherever it is taken leaves the other's state.
    void both_branches(const Stmt& stmt, Reg condition, TraceFrame& frame) {
        const Reg outer = t_.guard();
        const Reg budget = loop_budget_;
        const int most = most_budget_;
        const Reg otherwise = t_.emit(Op::Not, condition);
        const TraceFrame before = frame;

        t_.set_guard(outer == k_none ? condition : t_.emit(Op::And, outer, condition));
        statements(stmt.body, frame);
        const bool then_failed = t_.dead();
        const Reg then_budget = loop_budget_;
        const int then_most = most_budget_;
        TraceFrame taken = std::move(frame);

        frame = before;
        t_.set_dead(false);
        loop_budget_ = budget;
        most_budget_ = most;
        t_.set_guard(outer == k_none ? otherwise : t_.emit(Op::And, outer, otherwise));
        statements(stmt.orelse, frame);
        const bool else_failed = t_.dead();
        t_.set_guard(outer);
        if (!reason_.empty()) {
            return;
        }
        if (then_failed || else_failed) {
            t_.set_dead(then_failed && else_failed);
            if (else_failed) {
                frame = std::move(taken);
                loop_budget_ = then_budget;
                most_budget_ = then_most;
            }
            return;
        }
        loop_budget_ = t_.emit(Op::Select, condition, then_budget, loop_budget_);
        most_budget_ = std::max(most_budget_, then_most);
        const auto merge = [&](const std::vector<Reg>& then_values, std::vector<Reg>& into) {
            for (std::size_t k = 0; k < into.size(); ++k) {
                into[k] = t_.emit(Op::Select, condition, then_values[k], into[k]);
            }
        };
        merge(taken.scalars, frame.scalars);
        merge(taken.scalar_assigned, frame.scalar_assigned);
        for (std::size_t slot = 0; slot < frame.arrays.size(); ++slot) {
            merge(taken.arrays[slot], frame.arrays[slot]);
            merge(taken.element_assigned[slot], frame.element_assigned[slot]);
        }
    }

    Reg expression(const Expr& expr, TraceFrame& frame) {
        if (stopped()) {
            return nan();
        }
        const auto slot = static_cast<std::size_t>(expr.slot);
        switch (expr.kind) {
        case ExprKind::Number:
            return t_.constant(expr.number);
        case ExprKind::Name:
            if (expr.needs_init_check) {
                require(frame.scalar_assigned[slot]);
            }
            return frame.scalars[slot];
        case ExprKind::Element:
            return element(expr, frame);
        case ExprKind::Unary:
            return unary(expr, frame);
        case ExprKind::Binary:
            return binary(expr, frame);
        case ExprKind::Call:
            return expr.builtin != nullptr ? builtin_call(expr, frame) : object_call(expr, frame);
        case ExprKind::String:
            break;
        }
        return nan();
    }

    // The cases of expression() are out of line, as in the tree evaluator: inlined, their
    // locals would enlarge every level of the recursion, which goes as deep as the tree
    // (k_max_evaluation_depth levels; an ASan build overflowed the stack at 8,005).
    [[gnu::noinline]] Reg element(const Expr& expr, TraceFrame& frame) {
        const auto slot = static_cast<std::size_t>(expr.slot);
        const std::size_t i = expr.has_constant_index
                                  ? static_cast<std::size_t>(expr.constant_index)
                                  : index(expression(*expr.operands[0], frame),
                                          frame.arrays[slot].size(), expr.offset);
        if (stopped()) {
            return nan();
        }
        if (expr.needs_init_check) {
            require(frame.element_assigned[slot][i]);
        }
        return frame.arrays[slot][i];
    }

    [[gnu::noinline]] Reg unary(const Expr& expr, TraceFrame& frame) {
        const Reg value = expression(*expr.operands[0], frame);
        switch (expr.unary_op) {
        case UnaryOp::Plus:
            return value;
        case UnaryOp::Minus:
        case UnaryOp::Negate:
            return t_.emit(Op::Neg, value);
        case UnaryOp::Not:
            return t_.emit(Op::Not, value);
        }
        return value;
    }

    [[gnu::noinline]] Reg binary(const Expr& expr, TraceFrame& frame) {
        if (expr.is_square) {
            return t_.emit(Op::Square, expression(*expr.operands[0], frame));
        }
        // The reference evaluates operands right to left.
        const Reg right = expression(*expr.operands[1], frame);
        const Reg left = expression(*expr.operands[0], frame);
        switch (expr.binary_op) {
        case BinaryOp::Add:
            return t_.emit(Op::Add, left, right);
        case BinaryOp::Subtract:
            return t_.emit(Op::Sub, left, right);
        case BinaryOp::Multiply:
            return t_.emit(Op::Mul, left, right);
        case BinaryOp::Divide:
            return t_.emit(Op::Div, left, right);
        case BinaryOp::Power:
            return t_.emit(Op::Pow, left, right);
        case BinaryOp::Union:
            return t_.emit(Op::Union, left, right);
        case BinaryOp::Intersection:
        case BinaryOp::Product:
            return t_.emit(Op::Intersection, left, right);
        case BinaryOp::Difference:
            return t_.emit(Op::Subtraction, left, right);
        case BinaryOp::Less:
            return t_.emit(Op::Less, left, right);
        case BinaryOp::Greater:
            return t_.emit(Op::Less, right, left);
        case BinaryOp::LessEqual:
            return t_.emit(Op::LessEqual, left, right);
        case BinaryOp::GreaterEqual:
            return t_.emit(Op::LessEqual, right, left);
        case BinaryOp::Equal:
            return t_.emit(Op::Equal, left, right);
        case BinaryOp::NotEqual:
            return t_.emit(Op::NotEqual, left, right);
        case BinaryOp::And:
            return t_.emit(Op::And, left, right);
        case BinaryOp::Or:
            return t_.emit(Op::Or, left, right);
        }
        return nan();
    }

    // A whole array passed to a function must be completely assigned.
    void require_assigned(const Expr& arg, const TraceFrame& frame) {
        if (!arg.needs_init_check) {
            return;
        }
        for (const Reg assigned : frame.element_assigned[static_cast<std::size_t>(arg.slot)]) {
            require(assigned);
        }
    }

    [[gnu::noinline]] Reg builtin_call(const Expr& expr, TraceFrame& frame) {
        const std::size_t count = expr.operands.size();
        std::vector<ExpandArg> args(count);
        for (std::size_t k = count; k-- > 0;) {
            const Expr& arg = *expr.operands[k];
            if (arg.kind == ExprKind::Name && arg.symbol == SymbolKind::Array) {
                require_assigned(arg, frame);
                args[k].array = &frame.arrays[static_cast<std::size_t>(arg.slot)];
            } else {
                args[k].real = expression(arg, frame);
            }
        }
        if (stopped()) {
            return nan();
        }
        const Builtin& builtin = *expr.builtin;
        if (seen_arguments_ != nullptr) {
            see_array_arguments(expr, args, frame);
        }
        if (const auto it = direct_ops().find(builtin.name); it != direct_ops().end()) {
            return t_.emit(it->second, args[0].real, count > 1 ? args[1].real : k_none);
        }
        if (all_constant(args)) {
            return fold_call(builtin, args);
        }
        const Expansion expand = find_expansion(builtin.name);
        if (expand == nullptr && seen_arguments_ != nullptr) {
            return unknown_call(expr, args);
        }
        if (expand == nullptr) {
            unsupported(std::string(builtin.display_name) + " has no tape form yet", expr.offset);
            return nan();
        }
        Call call{t_, args, ""};
        const Reg value = expand(call);
        if (!call.reason.empty() && seen_arguments_ != nullptr) {
            return unknown_call(expr, args);
        }
        if (!call.reason.empty()) {
            unsupported(std::string(builtin.display_name) + " " + call.reason, expr.offset);
            return nan();
        }
        if (!t_.dead() && !t_.is_constant(value) && has_hint(builtin)) {
            t_.hint(hint(value, builtin, args));
        }
        return value;
    }

    // For constant_array_arguments, a call the tape cannot express: its value and what it
    // writes into its arrays unknown.
    Reg unknown_call(const Expr& expr, std::vector<ExpandArg>& args) {
        for (std::size_t k = 0; k < args.size(); ++k) {
            if (args[k].array != nullptr && expr.builtin->params[k].mutated) {
                std::fill(args[k].array->begin(), args[k].array->end(), unknown());
            }
        }
        return unknown();
    }

    IntervalHint hint(Reg value, const Builtin& builtin, const std::vector<ExpandArg>& args) const {
        IntervalHint hint{value, &builtin, {}, {}};
        const auto operand = [&](Reg r) {
            return t_.is_constant(r) ? HintOperand{k_none, t_.value(r)} : HintOperand{r, 0.0};
        };
        for (const ExpandArg& arg : args) {
            if (arg.array == nullptr) {
                hint.operands.push_back(operand(arg.real));
                hint.lengths.push_back(1);
                continue;
            }
            for (const Reg r : *arg.array) {
                hint.operands.push_back(operand(r));
            }
            hint.lengths.push_back(static_cast<std::uint32_t>(arg.array->size()));
        }
        return hint;
    }

    bool all_constant(const std::vector<ExpandArg>& args) const {
        for (const ExpandArg& arg : args) {
            if (arg.array == nullptr ? !t_.is_constant(arg.real)
                                     : !std::all_of(arg.array->begin(), arg.array->end(),
                                                    [&](Reg r) { return t_.is_constant(r); })) {
                return false;
            }
        }
        return true;
    }

    // A call on constants only (a colour conversion of constant colours): the built-in's own CPU
    // function at lowering, its value and the arrays it writes constants, whether it has a tape
    // form or not.
    Reg fold_call(const Builtin& builtin, std::vector<ExpandArg>& args) {
        std::vector<std::vector<double>> arrays(args.size());
        std::vector<ArgValue> values(args.size());
        for (std::size_t k = 0; k < args.size(); ++k) {
            if (args[k].array == nullptr) {
                values[k].real = t_.value(args[k].real);
                continue;
            }
            for (const Reg r : *args[k].array) {
                arrays[k].push_back(t_.value(r));
            }
            values[k].data = arrays[k].data();
            values[k].length = static_cast<int>(arrays[k].size());
        }
        EvalStatus status;
        const double value = builtin.cpu(values, status);
        if (status.failed()) {
            t_.fail();
            return nan();
        }
        for (std::size_t k = 0; k < args.size(); ++k) {
            for (std::size_t i = 0; i < arrays[k].size(); ++i) {
                (*args[k].array)[i] = t_.constant(arrays[k][i]);
            }
        }
        return t_.constant(value);
    }

    [[gnu::noinline]] Reg object_call(const Expr& expr, TraceFrame& frame) {
        TraceFrame callee = make_frame(expr.callee);
        for (std::size_t k = expr.operands.size(); k-- > 0;) {
            const Expr& arg = *expr.operands[k];
            require_assigned(arg, frame);
            callee.arrays[k] = frame.arrays[static_cast<std::size_t>(arg.slot)];
            callee.element_assigned[k].assign(callee.arrays[k].size(), one_);
        }
        if (expr.operands.size() == 2) {
            callee.arrays[k_slot_s].assign(1, zero_);
            callee.element_assigned[k_slot_s].assign(1, one_);
        }
        if (stopped()) {
            return nan();
        }
        return object(expr.callee, callee);
    }

    const CheckedProgram& program_;
    TapeBuilder t_;
    Reg zero_ = k_none;
    Reg one_ = k_none;
    std::string reason_;
    /// While iterations left (k_loop_cap at the start), and the most any path has left.
    Reg loop_budget_ = k_none;
    int most_budget_ = k_loop_cap;
    /// Set by find_constant_array_arguments.
    std::map<CallArgument, std::optional<std::vector<double>>>* seen_arguments_ = nullptr;
};

} // namespace

Expansion find_expansion(std::string_view name) {
    static const auto table = [] {
        std::unordered_map<std::string_view, Expansion> rows;
        for (const auto& group :
             {primitive_expansions(), transformation_expansions(), blend_expansions(),
              convolution_expansions(), attribute_expansions(), distance_expansions(),
              attribute_pattern_expansions()}) {
            for (const ExpansionRow& row : group) {
                rows.emplace(row.name, row.expand);
            }
        }
        return rows;
    }();
    const auto it = table.find(name);
    return it == table.end() ? nullptr : it->second;
}

LowerResult lower(const CheckedProgram& program, std::span<const double> params) {
    return Tracer(program).run(params);
}

std::map<CallArgument, std::vector<double>>
constant_array_arguments(const CheckedProgram& program) {
    return Tracer(program).find_constant_array_arguments();
}

} // namespace hf::tape
