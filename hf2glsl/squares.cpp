#include "hf2glsl/squares.hpp"

#include "hf2glsl/builtins.hpp"

namespace hf {
namespace {

bool writes_nothing(const Expr& call) {
    if (call.builtin == nullptr) {
        return false;
    }
    for (const ParamSpec& param : call.builtin->params) {
        if (param.mutated) {
            return false;
        }
    }
    return true;
}

bool same_pure(const Expr& a, const Expr& b) {
    if (a.kind != b.kind || a.operands.size() != b.operands.size()) {
        return false;
    }
    switch (a.kind) {
    case ExprKind::Number:
        if (a.number != b.number) {
            return false;
        }
        break;
    case ExprKind::Name:
        if (a.slot != b.slot || a.symbol != b.symbol) {
            return false;
        }
        break;
    case ExprKind::Element:
        if (a.slot != b.slot || a.has_constant_index != b.has_constant_index ||
            a.constant_index != b.constant_index) {
            return false;
        }
        break;
    case ExprKind::Call:
        if (a.builtin != b.builtin || !writes_nothing(a)) {
            return false;
        }
        break;
    case ExprKind::String:
        return false;
    case ExprKind::Unary:
        if (a.unary_op != b.unary_op) {
            return false;
        }
        break;
    case ExprKind::Binary:
        if (a.binary_op != b.binary_op) {
            return false;
        }
        break;
    }
    for (std::size_t i = 0; i < a.operands.size(); ++i) {
        if (!same_pure(*a.operands[i], *b.operands[i])) {
            return false;
        }
    }
    return true;
}

void mark(Expr& expr) {
    for (ExprPtr& operand : expr.operands) {
        mark(*operand);
    }
    if (expr.kind == ExprKind::Binary && expr.binary_op == BinaryOp::Multiply) {
        expr.is_square = same_pure(*expr.operands[0], *expr.operands[1]);
    }
}

void mark(std::vector<StmtPtr>& body) {
    for (StmtPtr& stmt : body) {
        for (Expr* expr : {stmt->index.get(), stmt->value.get()}) {
            if (expr != nullptr) {
                mark(*expr);
            }
        }
        mark(stmt->body);
        mark(stmt->orelse);
    }
}

} // namespace

void mark_squares(Program& program) {
    for (Object& object : program.objects) {
        mark(object.body);
    }
}

} // namespace hf
