#include "hf2glsl/point_dependence.hpp"

#include "hf2glsl/builtins.hpp"

namespace hf {

PointDependence::PointDependence(const Object& object, const ObjectLayout& layout)
    : scalars_(layout.scalars.size(), 0), arrays_(layout.arrays.size(), 0) {
    arrays_[static_cast<std::size_t>(k_slot_x)] = 1;
    arrays_[static_cast<std::size_t>(k_slot_s)] = 1;
    // Each pass marks at least one more variable or ends the loop.
    while (mark(object.body, false)) {
    }
}

bool PointDependence::set(std::vector<char>& flags, int slot) {
    if (slot < 0) {
        return false; // the object's own name: its result
    }
    char& flag = flags[static_cast<std::size_t>(slot)];
    if (flag) {
        return false;
    }
    flag = 1;
    return true;
}

bool PointDependence::depends(const Expr& expr) const {
    switch (expr.kind) {
    case ExprKind::Number:
    case ExprKind::String:
        return false;
    case ExprKind::Name:
    case ExprKind::Element: {
        const auto slot = static_cast<std::size_t>(expr.slot);
        const bool read =
            expr.symbol == SymbolKind::Array ? arrays_[slot] != 0 : scalars_[slot] != 0;
        return read || (!expr.operands.empty() && depends(*expr.operands[0]));
    }
    case ExprKind::Call:
        if (expr.builtin == nullptr) {
            return true;
        }
        break;
    case ExprKind::Unary:
    case ExprKind::Binary:
        break;
    }
    for (const ExprPtr& operand : expr.operands) {
        if (depends(*operand)) {
            return true;
        }
    }
    return false;
}

// The arrays a built-in call writes become dependent when any of its arguments is.
bool PointDependence::mark_writes(const Expr& expr) {
    bool changed = false;
    for (const ExprPtr& operand : expr.operands) {
        changed = mark_writes(*operand) || changed;
    }
    if (expr.kind != ExprKind::Call || expr.builtin == nullptr || !depends(expr)) {
        return changed;
    }
    for (std::size_t k = 0; k < expr.operands.size() && k < expr.builtin->params.size(); ++k) {
        const Expr& operand = *expr.operands[k];
        if (expr.builtin->params[k].mutated && operand.kind == ExprKind::Name &&
            operand.symbol == SymbolKind::Array) {
            changed = set(arrays_, operand.slot) || changed;
        }
    }
    return changed;
}

bool PointDependence::mark(const std::vector<StmtPtr>& body, bool under_dependent) {
    bool changed = false;
    for (const StmtPtr& stmt : body) {
        for (const Expr* expr : {stmt->index.get(), stmt->value.get()}) {
            if (expr != nullptr) {
                changed = mark_writes(*expr) || changed;
            }
        }
        switch (stmt->kind) {
        case StmtKind::Assign:
            if (under_dependent || depends(*stmt->value)) {
                changed = set(scalars_, stmt->slot) || changed;
            }
            break;
        case StmtKind::AssignElement:
            if (under_dependent || depends(*stmt->value) ||
                (stmt->index != nullptr && depends(*stmt->index))) {
                changed = set(arrays_, stmt->slot) || changed;
            }
            break;
        case StmtKind::AssignList:
            if (under_dependent) {
                changed = set(arrays_, stmt->slot) || changed;
            }
            break;
        case StmtKind::If:
        case StmtKind::While: {
            const bool inner = under_dependent || depends(*stmt->value);
            changed = mark(stmt->body, inner) || changed;
            changed = mark(stmt->orelse, inner) || changed;
            break;
        }
        }
    }
    return changed;
}

} // namespace hf
