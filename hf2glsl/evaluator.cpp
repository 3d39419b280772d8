#include "hf2glsl/evaluator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/tape_backend.hpp"

namespace hf {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// 0-based index of a rounded HyperFun index, or 0 after failing when out of range.
template <class Status> int checked_index(double position, std::size_t length, Status& status) {
    if (!(position >= 1 && position <= static_cast<double>(length))) {
        status.fail("array index out of range");
        return 0;
    }
    return static_cast<int>(position) - 1;
}

// The two value domains the frames below evaluate in: points (doubles, the reference's rules)
// and boxes (intervals, docs/interval.md). Each says how numbers, operators, conditions, indices
// and built-in calls work on its values.

struct PointDomain {
    using Value = double;
    using Status = EvalStatus;
    using Arg = ArgValue;
    static constexpr bool k_squares = false;

    static Value number(double v) { return v; }

    static Value unary(UnaryOp op, Value value) {
        switch (op) {
        case UnaryOp::Plus:
            return value;
        case UnaryOp::Minus:
        case UnaryOp::Negate:
            return -value;
        case UnaryOp::Not:
            return ops::truthy(value) ? 0.0 : 1.0;
        }
        return value;
    }

    static Value binary(BinaryOp op, Value left, Value right, Status& status) {
        switch (op) {
        case BinaryOp::Add:
            return left + right;
        case BinaryOp::Subtract:
            return left - right;
        case BinaryOp::Multiply:
            return left * right;
        case BinaryOp::Divide:
            return ops::divide(left, right, status);
        case BinaryOp::Power:
            return ops::power(left, right, status);
        case BinaryOp::Union:
            return ops::set_union(left, right);
        case BinaryOp::Intersection:
        case BinaryOp::Product:
            return ops::set_intersection(left, right);
        case BinaryOp::Difference:
            return ops::set_subtraction(left, right);
        case BinaryOp::Less:
            return left < right ? 1.0 : 0.0;
        case BinaryOp::Greater:
            return left > right ? 1.0 : 0.0;
        case BinaryOp::LessEqual:
            return left <= right ? 1.0 : 0.0;
        case BinaryOp::GreaterEqual:
            return left >= right ? 1.0 : 0.0;
        case BinaryOp::Equal:
            return ops::equal(left, right);
        case BinaryOp::NotEqual:
            return ops::not_equal(left, right);
        case BinaryOp::And:
            return ops::truthy(left) && ops::truthy(right) ? 1.0 : 0.0;
        case BinaryOp::Or:
            return ops::truthy(left) || ops::truthy(right) ? 1.0 : 0.0;
        }
        return k_nan;
    }

    static Value square(Value v) { return v * v; }

    static bool condition(Value v, Status&) { return ops::truthy(v); }

    /// An `if` condition: 1 true, 0 false (a point is never undecided).
    static int branch(Value v) { return ops::truthy(v) ? 1 : 0; }

    static Value join(Value a, Value) { return a; }

    static int index(Value value, std::size_t length, Status& status) {
        return checked_index(ops::round_half_up(value), length, status);
    }

    static Arg real_arg(Value v) { return {v, nullptr, 0}; }

    static Value call(const Builtin& builtin, std::span<const Arg> args, Status& status) {
        return builtin.cpu(args, status);
    }
};

struct IntervalDomain {
    using Value = Interval;
    using Status = IntervalStatus;
    using Arg = IntervalArg;
    static constexpr bool k_squares = true;

    static Value number(double v) { return iv::point(v); }

    static Value unary(UnaryOp op, Value value) {
        switch (op) {
        case UnaryOp::Plus:
            return value;
        case UnaryOp::Minus:
        case UnaryOp::Negate:
            return iv::neg(value);
        case UnaryOp::Not:
            return iv::logical_not(value);
        }
        return value;
    }

    static Value binary(BinaryOp op, Value left, Value right, Status& status) {
        switch (op) {
        case BinaryOp::Add:
            return iv::add(left, right);
        case BinaryOp::Subtract:
            return iv::sub(left, right);
        case BinaryOp::Multiply:
            return iv::mul(left, right);
        case BinaryOp::Divide:
            return iv::divide(left, right, status);
        case BinaryOp::Power:
            return iv::power(left, right, status);
        case BinaryOp::Union:
            return iv::set_union(left, right);
        case BinaryOp::Intersection:
        case BinaryOp::Product:
            return iv::set_intersection(left, right);
        case BinaryOp::Difference:
            return iv::set_subtraction(left, right);
        case BinaryOp::Less:
            return iv::less(left, right);
        case BinaryOp::Greater:
            return iv::less(right, left);
        case BinaryOp::LessEqual:
            return iv::less_equal(left, right);
        case BinaryOp::GreaterEqual:
            return iv::less_equal(right, left);
        case BinaryOp::Equal:
            return iv::equal(left, right);
        case BinaryOp::NotEqual:
            return iv::not_equal(left, right);
        case BinaryOp::And:
            return iv::logical_and(left, right);
        case BinaryOp::Or:
            return iv::logical_or(left, right);
        }
        return k_unknown_interval;
    }

    static Value square(Value v) { return iv::square(v); }

    static bool condition(Value v, Status& status) {
        const int truth = iv::truth(v);
        if (truth < 0) {
            status.give_up();
        }
        return truth > 0;
    }

    /// An `if` condition: 1 true and 0 false for every point of the box, -1 when it differs
    /// within the box (both branches are then taken and their states joined).
    static int branch(Value v) { return iv::truth(v); }

    static Value join(Value a, Value b) { return iv::hull(a, b); }

    // The index is the same for every point of the box, or the evaluation gives up.
    static int index(Value value, std::size_t length, Status& status) {
        const Interval position = iv::round_half_up(value);
        if (position.lo != position.hi) {
            status.give_up();
            return 0;
        }
        return checked_index(position.lo, length, status);
    }

    static Arg real_arg(Value v) { return {v, nullptr, 0}; }

    static Value call(const Builtin& builtin, std::span<const Arg> args, Status& status) {
        if (builtin.interval == nullptr) {
            status.give_up();
            return k_unknown_interval;
        }
        return builtin.interval(args, status);
    }
};

// Storage of one object's values during an evaluation.
template <class Value> struct Frame {
    std::vector<Value> scalars;
    std::vector<char> scalar_assigned;
    std::vector<std::vector<Value>> arrays;
    std::vector<std::vector<char>> element_assigned;

    explicit Frame(const ObjectLayout& layout)
        : scalars(layout.scalars.size(), Value{}), scalar_assigned(layout.scalars.size(), 0) {
        for (const ArraySlot& array : layout.arrays) {
            arrays.emplace_back(static_cast<std::size_t>(array.length), Value{});
            element_assigned.emplace_back(static_cast<std::size_t>(array.length), 0);
        }
    }

    void reset() {
        std::fill(scalar_assigned.begin(), scalar_assigned.end(), 0);
        for (std::size_t slot = static_cast<std::size_t>(k_slot_s) + 1; slot < arrays.size();
             ++slot) {
            std::fill(arrays[slot].begin(), arrays[slot].end(), Value{});
            std::fill(element_assigned[slot].begin(), element_assigned[slot].end(), 0);
        }
    }
};

} // namespace

// The evaluation of a program in one domain: one frame per object, reused by every evaluation.
template <class Domain> class Frames {
  public:
    using Value = typename Domain::Value;
    using Status = typename Domain::Status;
    using Arg = typename Domain::Arg;

    explicit Frames(const CheckedProgram& program) : program_(program) {
        for (const ObjectLayout& layout : program.layouts) {
            frames_.emplace_back(layout);
        }
    }

    /// The main object's value with x[1..3] = `position`; `status` tells whether it failed.
    Value run(const std::array<Value, 3>& position, const std::vector<double>& params,
              Status& status) {
        status_ = &status;
        loop_budget_ = k_loop_cap;
        const int main = program_.main_object;
        Frame<Value>& frame = frames_[static_cast<std::size_t>(main)];
        auto& x = frame.arrays[k_slot_x];
        std::fill(x.begin(), x.end(), Domain::number(0.0));
        for (std::size_t i = 0; i < x.size() && i < 3; ++i) {
            x[i] = position[i];
        }
        auto& a = frame.arrays[k_slot_a];
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = Domain::number(i < params.size() ? params[i] : 0.0);
        }
        auto& s = frame.arrays[k_slot_s];
        std::fill(s.begin(), s.end(), Domain::number(0.0));
        return object(main);
    }

    /// The main object's array in `slot` as the last run() left it.
    std::span<const Value> main_array(int slot) const {
        return frames_[static_cast<std::size_t>(program_.main_object)]
            .arrays[static_cast<std::size_t>(slot)];
    }

  private:
    bool failed() const { return status_->failed(); }
    void fail(const char* message) { status_->fail(message); }

    // Evaluates object `index` whose x, a and s arrays are already in its frame.
    Value object(int index) {
        const Object& object = program_.program.objects[static_cast<std::size_t>(index)];
        Frame<Value>& frame = frames_[static_cast<std::size_t>(index)];
        frame.reset();
        const std::size_t last = object.body.size() - 1;
        for (std::size_t i = 0; i < last; ++i) {
            statement(*object.body[i], frame);
            if (failed()) {
                return Domain::number(k_nan);
            }
        }
        return expression(*object.body[last]->value, frame);
    }

    void statements(const std::vector<StmtPtr>& body, Frame<Value>& frame) {
        for (const StmtPtr& stmt : body) {
            statement(*stmt, frame);
            if (failed()) {
                return;
            }
        }
    }

    void statement(const Stmt& stmt, Frame<Value>& frame) {
        switch (stmt.kind) {
        case StmtKind::Assign: {
            const Value value = expression(*stmt.value, frame);
            const auto slot = static_cast<std::size_t>(stmt.slot);
            frame.scalars[slot] = value;
            frame.scalar_assigned[slot] = 1;
            return;
        }
        case StmtKind::AssignElement: {
            const Value value = expression(*stmt.value, frame);
            const auto slot = static_cast<std::size_t>(stmt.slot);
            const int index = stmt.has_constant_index
                                  ? stmt.constant_index
                                  : Domain::index(expression(*stmt.index, frame),
                                                  frame.arrays[slot].size(), *status_);
            frame.arrays[slot][static_cast<std::size_t>(index)] = value;
            frame.element_assigned[slot][static_cast<std::size_t>(index)] = 1;
            return;
        }
        case StmtKind::AssignList: {
            const auto slot = static_cast<std::size_t>(stmt.slot);
            std::transform(stmt.list.begin(), stmt.list.end(), frame.arrays[slot].begin(),
                           Domain::number);
            std::fill(frame.element_assigned[slot].begin(), frame.element_assigned[slot].end(), 1);
            return;
        }
        case StmtKind::If: {
            const int truth = Domain::branch(expression(*stmt.value, frame));
            if (failed()) {
                return;
            }
            if (truth > 0) {
                statements(stmt.body, frame);
            } else if (truth == 0) {
                statements(stmt.orelse, frame);
            } else {
                both_branches(stmt, frame);
            }
            return;
        }
        case StmtKind::While:
            for (;;) {
                if (!Domain::condition(expression(*stmt.value, frame), *status_) || failed()) {
                    return;
                }
                if (loop_budget_ <= 0) {
                    fail("while loops ran more than 65000 iterations in one evaluation");
                    return;
                }
                --loop_budget_;
                statements(stmt.body, frame);
                if (failed()) {
                    return;
                }
            }
        }
    }

    // An `if` whose condition differs within the box (intervals only): each branch runs from the
    // same state, and the states are joined: the values' hulls, a variable assigned where either
    // branch assigned it (a point of the other branch that reads it fails, and failing points
    // are outside the guarantee). A branch that fails for every point it is taken at leaves the
    // other's state; the loop budget left is the smaller.
    [[gnu::noinline]] void both_branches(const Stmt& stmt, Frame<Value>& frame) {
        if constexpr (std::is_same_v<Status, IntervalStatus>) {
            join_branches(stmt, frame);
        }
    }

    void join_branches(const Stmt& stmt, Frame<Value>& frame) {
        const Frame<Value> before = frame;
        const Status status_before = *status_;
        const int budget_before = loop_budget_;
        statements(stmt.body, frame);
        Frame<Value> taken = frame;
        const Status taken_status = *status_;
        const int taken_budget = loop_budget_;
        frame = before;
        *status_ = status_before;
        loop_budget_ = budget_before;
        statements(stmt.orelse, frame);
        if (taken_status.gave_up) {
            status_->give_up();
        }
        if (status_->gave_up || (taken_status.all_failed && status_->all_failed)) {
            return;
        }
        loop_budget_ = std::min(loop_budget_, taken_budget);
        if (taken_status.all_failed) {
            return;
        }
        if (status_->all_failed) {
            frame = std::move(taken);
            *status_ = taken_status;
            return;
        }
        join_into(taken.scalars, taken.scalar_assigned, frame.scalars, frame.scalar_assigned);
        for (std::size_t slot = 0; slot < frame.arrays.size(); ++slot) {
            join_into(taken.arrays[slot], taken.element_assigned[slot], frame.arrays[slot],
                      frame.element_assigned[slot]);
        }
    }

    static void join_into(const std::vector<Value>& values, const std::vector<char>& assigned,
                          std::vector<Value>& into, std::vector<char>& into_assigned) {
        for (std::size_t k = 0; k < into.size(); ++k) {
            if (assigned[k] && into_assigned[k]) {
                into[k] = Domain::join(values[k], into[k]);
            } else if (assigned[k]) {
                into[k] = values[k];
                into_assigned[k] = 1;
            }
        }
    }

    Value expression(const Expr& expr, Frame<Value>& frame) {
        switch (expr.kind) {
        case ExprKind::Number:
            return Domain::number(expr.number);
        case ExprKind::Name: {
            const auto slot = static_cast<std::size_t>(expr.slot);
            if (expr.needs_init_check && !frame.scalar_assigned[slot]) {
                fail("a variable was read before it was assigned");
            }
            return frame.scalars[slot];
        }
        case ExprKind::Element: {
            const auto slot = static_cast<std::size_t>(expr.slot);
            const int index = expr.has_constant_index
                                  ? expr.constant_index
                                  : Domain::index(expression(*expr.operands[0], frame),
                                                  frame.arrays[slot].size(), *status_);
            if (expr.needs_init_check &&
                !frame.element_assigned[slot][static_cast<std::size_t>(index)]) {
                fail("an array element was read before it was assigned");
            }
            return frame.arrays[slot][static_cast<std::size_t>(index)];
        }
        case ExprKind::Unary:
            return Domain::unary(expr.unary_op, expression(*expr.operands[0], frame));
        case ExprKind::Binary: {
            // x * x of one pure expression: a square, whose interval is tighter than a product's.
            if (Domain::k_squares && expr.is_square) {
                return Domain::square(expression(*expr.operands[0], frame));
            }
            // The reference evaluates operands right to left.
            const Value right = expression(*expr.operands[1], frame);
            const Value left = expression(*expr.operands[0], frame);
            return Domain::binary(expr.binary_op, left, right, *status_);
        }
        case ExprKind::Call:
            return expr.builtin != nullptr ? builtin_call(expr, frame) : object_call(expr, frame);
        case ExprKind::String:
            break;
        }
        return Domain::number(k_nan);
    }

    // A whole array passed to a function must be completely assigned.
    void require_assigned(const Expr& arg, const Frame<Value>& frame) {
        if (!arg.needs_init_check) {
            return;
        }
        for (char assigned : frame.element_assigned[static_cast<std::size_t>(arg.slot)]) {
            if (!assigned) {
                fail("an array passed to a function has unassigned elements");
                return;
            }
        }
    }

    // Out of line, as object_call(): inlined into expression(), their locals would enlarge every
    // level of its recursion, which goes as deep as the tree (sanitizer builds overflowed).
    [[gnu::noinline]] Value builtin_call(const Expr& expr, Frame<Value>& frame) {
        std::array<Arg, 16> args{};
        const std::size_t count = expr.operands.size();
        for (std::size_t k = count; k-- > 0;) {
            const Expr& arg = *expr.operands[k];
            if (arg.kind == ExprKind::Name && arg.symbol == SymbolKind::Array) {
                require_assigned(arg, frame);
                auto& storage = frame.arrays[static_cast<std::size_t>(arg.slot)];
                args[k].data = storage.data();
                args[k].length = static_cast<int>(storage.size());
            } else {
                args[k] = Domain::real_arg(expression(arg, frame));
            }
        }
        return Domain::call(*expr.builtin, std::span<const Arg>(args.data(), count), *status_);
    }

    [[gnu::noinline]] Value object_call(const Expr& expr, Frame<Value>& frame) {
        Frame<Value>& callee = frames_[static_cast<std::size_t>(expr.callee)];
        for (std::size_t k = expr.operands.size(); k-- > 0;) {
            const Expr& arg = *expr.operands[k];
            require_assigned(arg, frame);
            callee.arrays[k] = frame.arrays[static_cast<std::size_t>(arg.slot)];
        }
        if (expr.operands.size() == 2) {
            callee.arrays[k_slot_s].assign(1, Domain::number(0.0));
        }
        return object(expr.callee);
    }

    const CheckedProgram& program_;
    std::vector<Frame<Value>> frames_;
    Status* status_ = nullptr;
    int loop_budget_ = 0;
};

class EvaluatorFrames : public Frames<PointDomain> {
  public:
    using Frames::Frames;
};

class IntervalFrames : public Frames<IntervalDomain> {
  public:
    using Frames::Frames;
};

Evaluator::Evaluator(std::shared_ptr<const CheckedProgram> program, std::vector<double> params)
    : program_(std::move(program)), params_(std::move(params)),
      frames_(std::make_unique<EvaluatorFrames>(*program_)),
      interval_frames_(std::make_unique<IntervalFrames>(*program_)) {}

Evaluator::~Evaluator() = default;

Evaluator::Evaluator(const Evaluator& other)
    : program_(other.program_), params_(other.params_),
      frames_(std::make_unique<EvaluatorFrames>(*program_)),
      interval_frames_(std::make_unique<IntervalFrames>(*program_)) {
    if (other.tape_) {
        tape_ = std::make_unique<TapeBackend>(other.tape_->tape());
    }
}

void Evaluator::use_tape(std::shared_ptr<const tape::Tape> tape) {
    tape_ = std::make_unique<TapeBackend>(std::move(tape));
}

const tape::Tape* Evaluator::tape() const { return tape_ ? tape_->tape().get() : nullptr; }

void Evaluator::focus(const tape::Tape& shorter) {
    if (!tape_) {
        throw std::logic_error("Evaluator::focus needs use_tape first");
    }
    tape_->focus(shorter);
}

void Evaluator::unfocus() {
    if (tape_) {
        tape_->unfocus();
    }
}

double Evaluator::sign_value(const glm::dvec3& p) {
    if (!tape_) {
        return value(p);
    }
    ++evaluations_;
    last_error_ = nullptr;
    return tape_->sign_value(p);
}

Interval Evaluator::sign_interval(const glm::dvec3& box_min, const glm::dvec3& box_max) {
    if (!tape_) {
        return interval(box_min, box_max);
    }
    ++intervals_;
    return tape_->sign_interval(box_min, box_max);
}

double Evaluator::value(const glm::dvec3& p) {
    ++evaluations_;
    if (tape_) {
        return tape_->value(p, last_error_);
    }
    EvalStatus status;
    const double result = frames_->run({p.x, p.y, p.z}, params_, status);
    last_error_ = status.error;
    return status.failed() ? k_nan : result;
}

void Evaluator::values(std::span<const glm::dvec3> points, std::span<double> out) {
    if (!tape_) {
        for (std::size_t k = 0; k < points.size(); ++k) {
            out[k] = value(points[k]);
        }
        return;
    }
    evaluations_ += static_cast<long long>(points.size());
    tape_->values(points, out);
}

std::span<const double> Evaluator::attributes() const {
    if (tape_) {
        return tape_->attributes();
    }
    const Object& object =
        program_->program.objects[static_cast<std::size_t>(program_->main_object)];
    if (!object.has_s) {
        return {};
    }
    return frames_->main_array(k_slot_s);
}

Interval Evaluator::interval(const glm::dvec3& box_min, const glm::dvec3& box_max) {
    ++intervals_;
    if (tape_) {
        return tape_->interval(box_min, box_max);
    }
    IntervalStatus status;
    const Interval result =
        interval_frames_->run({Interval{box_min.x, box_max.x}, Interval{box_min.y, box_max.y},
                               Interval{box_min.z, box_max.z}},
                              params_, status);
    if (status.gave_up) {
        return k_unknown_interval;
    }
    if (status.all_failed) {
        return {-k_inf, -k_inf};
    }
    return result;
}

glm::dvec3 Evaluator::gradient(const glm::dvec3& p, double h) {
    glm::dvec3 result;
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 step(0.0);
        step[axis] = h;
        result[axis] = (value(p + step) - value(p - step)) / (2.0 * h);
    }
    return result;
}

} // namespace hf
