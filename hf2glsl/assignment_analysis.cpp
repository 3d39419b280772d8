#include "hf2glsl/assignment_analysis.hpp"

#include <algorithm>

namespace hf {

namespace {

// What is certainly assigned at one point of the program.
struct AssignedState {
    std::vector<char> scalars;
    std::vector<std::vector<char>> elements; // per array slot, per element

    static AssignedState start(const ObjectLayout& layout) {
        AssignedState state;
        state.scalars.assign(layout.scalars.size(), 0);
        for (std::size_t slot = 0; slot < layout.arrays.size(); ++slot) {
            const bool header = slot <= static_cast<std::size_t>(k_slot_s);
            state.elements.emplace_back(static_cast<std::size_t>(layout.arrays[slot].length),
                                        header ? 1 : 0);
        }
        return state;
    }

    bool array_complete(int slot) const {
        const auto& flags = elements[static_cast<std::size_t>(slot)];
        return std::all_of(flags.begin(), flags.end(), [](char f) { return f != 0; });
    }

    // Keeps only what both states have assigned (the join after if/else).
    void intersect(const AssignedState& other) {
        for (std::size_t i = 0; i < scalars.size(); ++i) {
            scalars[i] = static_cast<char>(scalars[i] && other.scalars[i]);
        }
        for (std::size_t a = 0; a < elements.size(); ++a) {
            for (std::size_t e = 0; e < elements[a].size(); ++e) {
                elements[a][e] = static_cast<char>(elements[a][e] && other.elements[a][e]);
            }
        }
    }
};

class Analysis {
  public:
    explicit Analysis(ObjectLayout& layout) : layout_(layout) {}

    void statements(std::vector<StmtPtr>& body, AssignedState& state) {
        for (StmtPtr& stmt : body) {
            statement(*stmt, state);
        }
    }

  private:
    void statement(Stmt& stmt, AssignedState& state) {
        switch (stmt.kind) {
        case StmtKind::Assign:
            expression(*stmt.value, state);
            if (stmt.slot >= 0) {
                state.scalars[static_cast<std::size_t>(stmt.slot)] = 1;
            }
            break;
        case StmtKind::AssignElement:
            expression(*stmt.value, state);
            expression(*stmt.index, state);
            if (stmt.has_constant_index) {
                state.elements[static_cast<std::size_t>(stmt.slot)]
                              [static_cast<std::size_t>(stmt.constant_index)] = 1;
            }
            break;
        case StmtKind::AssignList: {
            auto& flags = state.elements[static_cast<std::size_t>(stmt.slot)];
            std::fill(flags.begin(), flags.end(), 1);
            break;
        }
        case StmtKind::If: {
            expression(*stmt.value, state);
            AssignedState otherwise = state;
            statements(stmt.body, state);
            statements(stmt.orelse, otherwise);
            state.intersect(otherwise);
            break;
        }
        case StmtKind::While: {
            // The body may run zero times; reads in it are checked against the state before
            // the loop, which can only under-approximate later iterations (safe).
            expression(*stmt.value, state);
            AssignedState inside = state;
            statements(stmt.body, inside);
            break;
        }
        }
    }

    void expression(Expr& expr, AssignedState& state) {
        for (ExprPtr& operand : expr.operands) {
            expression(*operand, state);
        }
        if (expr.kind == ExprKind::Name && expr.symbol == SymbolKind::Scalar) {
            if (!state.scalars[static_cast<std::size_t>(expr.slot)]) {
                expr.needs_init_check = true;
                layout_.scalars[static_cast<std::size_t>(expr.slot)].tracked = true;
            }
        } else if (expr.kind == ExprKind::Name && expr.symbol == SymbolKind::Array) {
            if (!state.array_complete(expr.slot)) {
                expr.needs_init_check = true;
                layout_.arrays[static_cast<std::size_t>(expr.slot)].tracked = true;
            }
        } else if (expr.kind == ExprKind::Element) {
            const auto& flags = state.elements[static_cast<std::size_t>(expr.slot)];
            const bool assigned = expr.has_constant_index
                                      ? flags[static_cast<std::size_t>(expr.constant_index)] != 0
                                      : state.array_complete(expr.slot);
            if (!assigned) {
                expr.needs_init_check = true;
                layout_.arrays[static_cast<std::size_t>(expr.slot)].tracked = true;
            }
        }
    }

    ObjectLayout& layout_;
};

} // namespace

void analyse_assignments(Object& object, ObjectLayout& layout) {
    AssignedState state = AssignedState::start(layout);
    Analysis(layout).statements(object.body, state);
}

} // namespace hf
