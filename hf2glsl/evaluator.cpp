#include "hf2glsl/evaluator.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/checked_program.hpp"

namespace hf {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// Storage of one object's values during an evaluation.
struct Frame {
    std::vector<double> scalars;
    std::vector<char> scalar_assigned;
    std::vector<std::vector<double>> arrays;
    std::vector<std::vector<char>> element_assigned;

    explicit Frame(const ObjectLayout& layout)
        : scalars(layout.scalars.size(), 0.0), scalar_assigned(layout.scalars.size(), 0) {
        for (const ArraySlot& array : layout.arrays) {
            arrays.emplace_back(static_cast<std::size_t>(array.length), 0.0);
            element_assigned.emplace_back(static_cast<std::size_t>(array.length), 0);
        }
    }

    void reset() {
        std::fill(scalar_assigned.begin(), scalar_assigned.end(), 0);
        for (std::size_t slot = static_cast<std::size_t>(k_slot_s) + 1; slot < arrays.size();
             ++slot) {
            std::fill(arrays[slot].begin(), arrays[slot].end(), 0.0);
            std::fill(element_assigned[slot].begin(), element_assigned[slot].end(), 0);
        }
    }
};

} // namespace

class EvaluatorFrames {
  public:
    explicit EvaluatorFrames(const CheckedProgram& program) : program_(program) {
        for (const ObjectLayout& layout : program.layouts) {
            frames_.emplace_back(layout);
        }
    }

    double run(const glm::dvec3& p, const std::vector<double>& params, EvalStatus& status) {
        status_ = &status;
        loop_budget_ = k_loop_cap;
        const int main = program_.main_object;
        Frame& frame = frames_[static_cast<std::size_t>(main)];
        auto& x = frame.arrays[k_slot_x];
        std::fill(x.begin(), x.end(), 0.0);
        for (std::size_t i = 0; i < x.size() && i < 3; ++i) {
            x[i] = p[static_cast<glm::length_t>(i)];
        }
        auto& a = frame.arrays[k_slot_a];
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = i < params.size() ? params[i] : 0.0;
        }
        auto& s = frame.arrays[k_slot_s];
        std::fill(s.begin(), s.end(), 0.0);
        const double value = object(main);
        return status.failed() ? k_nan : value;
    }

  private:
    bool failed() const { return status_->failed(); }
    void fail(const char* message) { status_->fail(message); }

    // Evaluates object `index` whose x, a and s arrays are already in its frame.
    double object(int index) {
        const Object& object = program_.program.objects[static_cast<std::size_t>(index)];
        Frame& frame = frames_[static_cast<std::size_t>(index)];
        frame.reset();
        const std::size_t last = object.body.size() - 1;
        for (std::size_t i = 0; i < last; ++i) {
            statement(*object.body[i], frame);
            if (failed()) {
                return k_nan;
            }
        }
        return expression(*object.body[last]->value, frame);
    }

    void statements(const std::vector<StmtPtr>& body, Frame& frame) {
        for (const StmtPtr& stmt : body) {
            statement(*stmt, frame);
            if (failed()) {
                return;
            }
        }
    }

    void statement(const Stmt& stmt, Frame& frame) {
        switch (stmt.kind) {
        case StmtKind::Assign: {
            const double value = expression(*stmt.value, frame);
            const auto slot = static_cast<std::size_t>(stmt.slot);
            frame.scalars[slot] = value;
            frame.scalar_assigned[slot] = 1;
            return;
        }
        case StmtKind::AssignElement: {
            const double value = expression(*stmt.value, frame);
            const auto slot = static_cast<std::size_t>(stmt.slot);
            const int index = stmt.has_constant_index
                                  ? stmt.constant_index
                                  : element_index(expression(*stmt.index, frame),
                                                  frame.arrays[slot].size());
            frame.arrays[slot][static_cast<std::size_t>(index)] = value;
            frame.element_assigned[slot][static_cast<std::size_t>(index)] = 1;
            return;
        }
        case StmtKind::AssignList: {
            const auto slot = static_cast<std::size_t>(stmt.slot);
            std::copy(stmt.list.begin(), stmt.list.end(), frame.arrays[slot].begin());
            std::fill(frame.element_assigned[slot].begin(), frame.element_assigned[slot].end(), 1);
            return;
        }
        case StmtKind::If:
            if (ops::truthy(expression(*stmt.value, frame))) {
                statements(stmt.body, frame);
            } else {
                statements(stmt.orelse, frame);
            }
            return;
        case StmtKind::While:
            for (;;) {
                if (!ops::truthy(expression(*stmt.value, frame)) || failed()) {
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

    // 0-based index of a HyperFun index value, or 0 after failing when out of range.
    int element_index(double value, std::size_t length) {
        const double position = ops::round_half_up(value);
        if (!(position >= 1 && position <= static_cast<double>(length))) {
            fail("array index out of range");
            return 0;
        }
        return static_cast<int>(position) - 1;
    }

    double expression(const Expr& expr, Frame& frame) {
        switch (expr.kind) {
        case ExprKind::Number:
            return expr.number;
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
                                  : element_index(expression(*expr.operands[0], frame),
                                                  frame.arrays[slot].size());
            if (expr.needs_init_check &&
                !frame.element_assigned[slot][static_cast<std::size_t>(index)]) {
                fail("an array element was read before it was assigned");
            }
            return frame.arrays[slot][static_cast<std::size_t>(index)];
        }
        case ExprKind::Unary:
            return unary(expr, expression(*expr.operands[0], frame));
        case ExprKind::Binary: {
            // The reference evaluates operands right to left.
            const double right = expression(*expr.operands[1], frame);
            const double left = expression(*expr.operands[0], frame);
            return binary(expr.binary_op, left, right);
        }
        case ExprKind::Call:
            return expr.builtin != nullptr ? builtin_call(expr, frame) : object_call(expr, frame);
        case ExprKind::String:
            break;
        }
        return k_nan;
    }

    static double unary(const Expr& expr, double value) {
        switch (expr.unary_op) {
        case UnaryOp::Plus: return value;
        case UnaryOp::Minus:
        case UnaryOp::Negate: return -value;
        case UnaryOp::Not: return ops::truthy(value) ? 0.0 : 1.0;
        }
        return value;
    }

    double binary(BinaryOp op, double left, double right) {
        switch (op) {
        case BinaryOp::Add: return left + right;
        case BinaryOp::Subtract: return left - right;
        case BinaryOp::Multiply: return left * right;
        case BinaryOp::Divide: return ops::divide(left, right, *status_);
        case BinaryOp::Power: return ops::power(left, right, *status_);
        case BinaryOp::Union: return ops::set_union(left, right);
        case BinaryOp::Intersection:
        case BinaryOp::Product: return ops::set_intersection(left, right);
        case BinaryOp::Difference: return ops::set_subtraction(left, right);
        case BinaryOp::Less: return left < right ? 1.0 : 0.0;
        case BinaryOp::Greater: return left > right ? 1.0 : 0.0;
        case BinaryOp::LessEqual: return left <= right ? 1.0 : 0.0;
        case BinaryOp::GreaterEqual: return left >= right ? 1.0 : 0.0;
        case BinaryOp::Equal: return ops::equal(left, right);
        case BinaryOp::NotEqual: return ops::not_equal(left, right);
        case BinaryOp::And: return ops::truthy(left) && ops::truthy(right) ? 1.0 : 0.0;
        case BinaryOp::Or: return ops::truthy(left) || ops::truthy(right) ? 1.0 : 0.0;
        }
        return k_nan;
    }

    // A whole array passed to a function must be completely assigned.
    void require_assigned(const Expr& arg, const Frame& frame) {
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
    [[gnu::noinline]] double builtin_call(const Expr& expr, Frame& frame) {
        std::array<ArgValue, 16> args{};
        const std::size_t count = expr.operands.size();
        for (std::size_t k = count; k-- > 0;) {
            const Expr& arg = *expr.operands[k];
            if (arg.kind == ExprKind::Name && arg.symbol == SymbolKind::Array) {
                require_assigned(arg, frame);
                auto& storage = frame.arrays[static_cast<std::size_t>(arg.slot)];
                args[k].data = storage.data();
                args[k].length = static_cast<int>(storage.size());
            } else {
                args[k].real = expression(arg, frame);
            }
        }
        return expr.builtin->cpu(std::span<const ArgValue>(args.data(), count), *status_);
    }

    [[gnu::noinline]] double object_call(const Expr& expr, Frame& frame) {
        Frame& callee = frames_[static_cast<std::size_t>(expr.callee)];
        for (std::size_t k = expr.operands.size(); k-- > 0;) {
            const Expr& arg = *expr.operands[k];
            require_assigned(arg, frame);
            callee.arrays[k] = frame.arrays[static_cast<std::size_t>(arg.slot)];
        }
        if (expr.operands.size() == 2) {
            callee.arrays[k_slot_s].assign(1, 0.0);
        }
        return object(expr.callee);
    }

    const CheckedProgram& program_;
    std::vector<Frame> frames_;
    EvalStatus* status_ = nullptr;
    int loop_budget_ = 0;
};

Evaluator::Evaluator(std::shared_ptr<const CheckedProgram> program, std::vector<double> params)
    : program_(std::move(program)), params_(std::move(params)),
      frames_(std::make_unique<EvaluatorFrames>(*program_)) {}

Evaluator::~Evaluator() = default;

Evaluator::Evaluator(const Evaluator& other)
    : program_(other.program_), params_(other.params_),
      frames_(std::make_unique<EvaluatorFrames>(*program_)) {}

double Evaluator::value(const glm::dvec3& p) {
    ++evaluations_;
    EvalStatus status;
    const double result = frames_->run(p, params_, status);
    last_error_ = status.error;
    return result;
}

Interval Evaluator::interval(const glm::dvec3& /*box_min*/, const glm::dvec3& /*box_max*/) {
    ++intervals_;
    return k_unknown_interval;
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
