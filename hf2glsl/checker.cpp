#include "hf2glsl/checker.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <set>

#include "hf2glsl/assignment_analysis.hpp"
#include "hf2glsl/builtins.hpp"
#include "hf2glsl/parser.hpp"
#include "hf2glsl/runtime.hpp"

namespace hf {

std::optional<int> choose_object(const Program& program, const std::string& requested,
                                 DiagnosticSink& sink) {
    if (program.objects.empty()) {
        return std::nullopt;
    }
    std::string wanted;
    for (char c : requested) {
        wanted += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    const std::string name = wanted.empty() ? "my_model" : wanted;
    for (std::size_t i = 0; i < program.objects.size(); ++i) {
        if (program.objects[i].name == name) {
            return static_cast<int>(i);
        }
    }
    if (!wanted.empty()) {
        std::string known;
        for (const Object& object : program.objects) {
            known += (known.empty() ? "" : ", ") + object.name;
        }
        sink.error(0, "no object named '" + wanted + "' in this file (it defines: " + known + ")");
        return std::nullopt;
    }
    return 0;
}

namespace {

std::string ordinal_argument(std::size_t index) {
    return "argument " + std::to_string(index + 1);
}

// "3", "N", "3*N", "3*N+3"
std::string length_formula(const ArrayLength& rule) {
    if (rule.per_n == 0) {
        return std::to_string(rule.extra);
    }
    std::string text = rule.per_n == 1 ? "N" : std::to_string(rule.per_n) + "*N";
    if (rule.extra != 0) {
        text += "+" + std::to_string(rule.extra);
    }
    return text;
}

class ObjectChecker {
  public:
    ObjectChecker(Program& program, int index, DiagnosticSink& sink)
        : program_(program), object_(program.objects[static_cast<std::size_t>(index)]),
          index_(index), sink_(sink) {}

    ObjectLayout run() {
        declare_arrays();
        const std::size_t count = object_.body.size();
        for (std::size_t i = 0; i < count; ++i) {
            statement(*object_.body[i], i + 1 == count);
        }
        check_result_statement();
        return std::move(layout_);
    }

  private:
    // ---- names ---------------------------------------------------------------------------

    int find_object(const std::string& name) const {
        for (std::size_t i = 0; i < program_.objects.size(); ++i) {
            if (program_.objects[i].name == name) {
                return static_cast<int>(i);
            }
        }
        return -1;
    }

    int find_array(const std::string& name) const {
        const auto found = arrays_.find(name);
        return found == arrays_.end() ? -1 : found->second;
    }

    int find_scalar(const std::string& name) const {
        const auto found = scalars_.find(name);
        return found == scalars_.end() ? -1 : found->second;
    }

    void declare_arrays() {
        layout_.arrays.push_back({"x", object_.x_length, false});
        layout_.arrays.push_back({"a", object_.a_length, false});
        layout_.arrays.push_back({"s", object_.s_length, false});
        arrays_["x"] = k_slot_x;
        arrays_["a"] = k_slot_a;
        arrays_["s"] = k_slot_s;
        for (const ArrayDecl& decl : object_.arrays) {
            if (find_builtin(decl.name) != nullptr) {
                sink_.error(decl.offset, "'" + decl.name +
                                             "' is a library function and cannot name an array");
                continue;
            }
            if (decl.name == object_.name) {
                sink_.error(decl.offset, "'" + decl.name +
                                             "' is the object's result and cannot name an array");
                continue;
            }
            if (find_array(decl.name) >= 0) {
                sink_.error(decl.offset, "array '" + decl.name + "' is declared twice");
                continue;
            }
            arrays_[decl.name] = static_cast<int>(layout_.arrays.size());
            layout_.arrays.push_back({decl.name, decl.length, false});
        }
    }

    // ---- statements ----------------------------------------------------------------------

    void statement(Stmt& stmt, bool is_last_top_level) {
        switch (stmt.kind) {
        case StmtKind::Assign:
            // "v = w" with v an array gets one message, about the target.
            if (!(find_array(stmt.name) >= 0 && stmt.value->kind == ExprKind::Name)) {
                expression(*stmt.value);
            }
            assign_scalar(stmt, is_last_top_level);
            break;
        case StmtKind::AssignElement:
            expression(*stmt.value);
            expression(*stmt.index);
            assign_element(stmt);
            break;
        case StmtKind::AssignList:
            assign_list(stmt);
            break;
        case StmtKind::If:
            expression(*stmt.value);
            for (StmtPtr& inner : stmt.body) {
                statement(*inner, false);
            }
            for (StmtPtr& inner : stmt.orelse) {
                statement(*inner, false);
            }
            break;
        case StmtKind::While:
            expression(*stmt.value);
            for (StmtPtr& inner : stmt.body) {
                statement(*inner, false);
            }
            break;
        }
    }

    // Reports a target that is not a plain variable; returns true when it is one.
    bool check_scalar_target(const Stmt& stmt) {
        const std::string& name = stmt.name;
        if (name == "x" || name == "a") {
            sink_.error(stmt.offset, "'" + name +
                                         "' is read-only; copy it into an array to change it");
            return false;
        }
        if (find_array(name) >= 0) {
            sink_.error(stmt.offset, "'" + name + "' is an array; assign an element ('" + name +
                                         "[i] = ...') or a list ('" + name + " = [...]')");
            return false;
        }
        if (const Builtin* builtin = find_builtin(name)) {
            sink_.error(stmt.offset, "'" + std::string(builtin->display_name) +
                                         "' is a library function and cannot be assigned");
            return false;
        }
        return true;
    }

    void assign_scalar(Stmt& stmt, bool is_last_top_level) {
        if (stmt.name == object_.name) {
            if (!is_last_top_level) {
                sink_.error(stmt.offset, "the result '" + object_.name +
                                             "' must be assigned once, by the last statement of "
                                             "the body, outside any 'if' or 'while'");
            }
            return;
        }
        if (!check_scalar_target(stmt)) {
            return;
        }
        int slot = find_scalar(stmt.name);
        if (slot < 0) {
            slot = static_cast<int>(layout_.scalars.size());
            scalars_[stmt.name] = slot;
            layout_.scalars.push_back({stmt.name, false});
        }
        stmt.slot = slot;
    }

    // The array an element or list assignment writes, or -1 after reporting why not.
    int target_array(const Stmt& stmt) {
        if (stmt.name == "x" || stmt.name == "a") {
            sink_.error(stmt.offset, "'" + stmt.name +
                                         "' is read-only; copy it into an array to change it");
            return -1;
        }
        const int slot = find_array(stmt.name);
        if (slot < 0) {
            if (find_scalar(stmt.name) >= 0) {
                sink_.error(stmt.offset, "'" + stmt.name + "' is not an array");
            } else {
                sink_.error(stmt.offset, "unknown array '" + stmt.name +
                                             "'; declare it with 'array " + stmt.name +
                                             "[n];' at the start of the body");
            }
        }
        return slot;
    }

    void assign_element(Stmt& stmt) {
        stmt.slot = target_array(stmt);
        if (stmt.slot < 0) {
            return;
        }
        if (auto index = constant_index(*stmt.index, stmt.slot)) {
            stmt.has_constant_index = true;
            stmt.constant_index = *index;
        }
    }

    void assign_list(Stmt& stmt) {
        stmt.slot = target_array(stmt);
        if (stmt.slot < 0) {
            return;
        }
        const ArraySlot& array = layout_.arrays[static_cast<std::size_t>(stmt.slot)];
        if (static_cast<int>(stmt.list.size()) != array.length) {
            sink_.error(stmt.offset, "array '" + array.name + "' has " +
                                         std::to_string(array.length) + " elements but the list "
                                         "gives " + std::to_string(stmt.list.size()));
        }
    }

    // A literal index, checked against the array's length; nullopt for computed indices.
    std::optional<int> constant_index(const Expr& index, int array_slot) {
        if (index.kind != ExprKind::Number) {
            return std::nullopt;
        }
        const ArraySlot& array = layout_.arrays[static_cast<std::size_t>(array_slot)];
        const double position = ops::round_half_up(index.number);
        if (position < 1 || position > array.length) {
            char shown[32];
            std::snprintf(shown, sizeof shown, "%g", index.number);
            sink_.error(index.offset, "index " + std::string(shown) + " is out of range for '" +
                                          array.name + "', which has " +
                                          std::to_string(array.length) + " elements (indices "
                                          "start at 1)");
            return std::nullopt;
        }
        return static_cast<int>(position) - 1;
    }

    void check_result_statement() {
        const bool ends_with_result =
            !object_.body.empty() && object_.body.back()->kind == StmtKind::Assign &&
            object_.body.back()->name == object_.name;
        if (!ends_with_result) {
            sink_.error(object_.end_offset, "object '" + object_.name +
                                                "' must end its body with '" + object_.name +
                                                " = ...;'");
        }
    }

    // ---- expressions ---------------------------------------------------------------------

    void expression(Expr& expr) {
        switch (expr.kind) {
        case ExprKind::Number:
            return;
        case ExprKind::String:
            sink_.error(expr.offset, "no library function takes a string argument");
            return;
        case ExprKind::Name:
            name(expr, false);
            return;
        case ExprKind::Element:
            element(expr);
            return;
        case ExprKind::Call:
            call(expr);
            return;
        case ExprKind::Unary:
        case ExprKind::Binary:
            for (ExprPtr& operand : expr.operands) {
                expression(*operand);
            }
            return;
        }
    }

    // A bare name: a scalar, or (only where `array_expected`) an array.
    void name(Expr& expr, bool array_expected) {
        if (const int slot = find_array(expr.name); slot >= 0) {
            expr.symbol = SymbolKind::Array;
            expr.slot = slot;
            if (!array_expected) {
                sink_.error(expr.offset, "'" + expr.name + "' is an array; use an element ('" +
                                             expr.name + "[i]')");
            }
            return;
        }
        if (const int slot = find_scalar(expr.name); slot >= 0) {
            expr.symbol = SymbolKind::Scalar;
            expr.slot = slot;
            if (array_expected) {
                sink_.error(expr.offset, "'" + expr.name + "' is a number, not an array");
            }
            return;
        }
        unknown_name(expr);
    }

    void unknown_name(const Expr& expr) {
        if (expr.name == object_.name) {
            sink_.error(expr.offset, "'" + expr.name + "' is this object's result and cannot be "
                                                       "read");
        } else if (const Builtin* builtin = find_builtin(expr.name)) {
            sink_.error(expr.offset, "'" + std::string(builtin->display_name) +
                                         "' is a library function; call it with arguments");
        } else if (find_object(expr.name) >= 0) {
            sink_.error(expr.offset,
                        "'" + expr.name + "' is an object; call it as '" + expr.name + "(x, a)'");
        } else if (assigned_later(expr.name)) {
            sink_.error(expr.offset, "'" + expr.name + "' is used before it is assigned");
        } else {
            sink_.error(expr.offset, "unknown name '" + expr.name + "'");
        }
    }

    // True when some later statement of the object assigns `name` (for a clearer message).
    bool assigned_later(const std::string& name) const {
        bool found = false;
        auto visit = [&](auto&& self, const std::vector<StmtPtr>& body) -> void {
            for (const StmtPtr& stmt : body) {
                if (stmt->kind == StmtKind::Assign && stmt->name == name) {
                    found = true;
                }
                self(self, stmt->body);
                self(self, stmt->orelse);
            }
        };
        visit(visit, object_.body);
        return found;
    }

    void element(Expr& expr) {
        expression(*expr.operands[0]);
        const int slot = find_array(expr.name);
        if (slot < 0) {
            if (find_scalar(expr.name) >= 0) {
                sink_.error(expr.offset, "'" + expr.name + "' is a number, not an array");
            } else {
                sink_.error(expr.offset, "unknown array '" + expr.name + "'");
            }
            return;
        }
        expr.symbol = SymbolKind::Array;
        expr.slot = slot;
        if (auto index = constant_index(*expr.operands[0], slot)) {
            expr.has_constant_index = true;
            expr.constant_index = *index;
        }
    }

    int array_length(const Expr& expr) const {
        return layout_.arrays[static_cast<std::size_t>(expr.slot)].length;
    }

    void call(Expr& expr) {
        if (const Builtin* builtin = find_builtin(expr.name)) {
            expr.builtin = builtin;
            builtin_call(expr, *builtin);
            return;
        }
        const int callee = find_object(expr.name);
        if (callee < 0) {
            sink_.error(expr.offset, "unknown function '" + expr.name + "'");
            for (ExprPtr& operand : expr.operands) {
                if (operand->kind != ExprKind::Name && operand->kind != ExprKind::String) {
                    expression(*operand); // bare names may be arrays: no cascade of errors
                }
            }
            return;
        }
        if (callee == index_) {
            sink_.error(expr.offset, "object '" + expr.name +
                                         "' cannot call itself (recursion is not allowed)");
            return;
        }
        if (callee > index_) {
            sink_.error(expr.offset, "object '" + expr.name + "' is defined later in the file; "
                                     "an object can call only the objects before it");
            return;
        }
        expr.callee = callee;
        object_call(expr, program_.objects[static_cast<std::size_t>(callee)]);
    }

    // Resolves argument `i` of a call as an array name; false after reporting otherwise.
    bool array_argument(Expr& arg, const std::string& callee, std::size_t i) {
        if (arg.kind != ExprKind::Name) {
            if (arg.kind != ExprKind::String) {
                expression(arg);
            }
            sink_.error(arg.offset, ordinal_argument(i) + " of " + callee +
                                        " must be the name of an array");
            return false;
        }
        name(arg, true);
        return arg.symbol == SymbolKind::Array;
    }

    void builtin_call(Expr& expr, const Builtin& builtin) {
        const std::string callee(builtin.display_name);
        if (expr.operands.size() != builtin.params.size()) {
            sink_.error(expr.offset, callee + " takes " + std::to_string(builtin.params.size()) +
                                         " arguments but " +
                                         std::to_string(expr.operands.size()) + " were given");
            for (ExprPtr& operand : expr.operands) {
                if (operand->kind != ExprKind::Name && operand->kind != ExprKind::String) {
                    expression(*operand);
                }
            }
            return;
        }
        bool arrays_ok = true;
        for (std::size_t i = 0; i < expr.operands.size(); ++i) {
            Expr& arg = *expr.operands[i];
            if (builtin.params[i].kind == ArgKind::Array) {
                arrays_ok = array_argument(arg, callee, i) && arrays_ok;
                if (builtin.params[i].mutated && arg.symbol == SymbolKind::Array &&
                    (arg.slot == k_slot_a)) {
                    sink_.error(arg.offset, callee + " writes into " + ordinal_argument(i) +
                                                ", but 'a' is read-only");
                }
            } else if (arg.kind == ExprKind::Name && find_array(arg.name) >= 0) {
                sink_.error(arg.offset, ordinal_argument(i) + " of " + callee +
                                            " must be a number, but '" + arg.name +
                                            "' is an array");
            } else if (arg.kind == ExprKind::String) {
                sink_.error(arg.offset, ordinal_argument(i) + " of " + callee +
                                            " must be a number, not a string");
            } else {
                expression(arg);
            }
        }
        if (arrays_ok) {
            check_array_lengths(expr, builtin);
        }
    }

    void check_array_lengths(const Expr& expr, const Builtin& builtin) {
        const std::string callee(builtin.display_name);
        std::optional<int> n;
        std::size_t n_source = 0;
        for (std::size_t i = 0; i < builtin.params.size(); ++i) {
            const ParamSpec& param = builtin.params[i];
            if (param.kind != ArgKind::Array || !param.length.defines_n) {
                continue;
            }
            const Expr& arg = *expr.operands[i];
            const int length = array_length(arg);
            const int rest = length - param.length.extra;
            const int per_n = std::max(param.length.per_n, 1);
            if (rest < per_n || rest % per_n != 0) {
                sink_.error(arg.offset, ordinal_argument(i) + " of " + callee + " must have " +
                                            length_formula(param.length) +
                                            " elements for some N >= 1, but '" + arg.name +
                                            "' has " + std::to_string(length));
                return;
            }
            n = rest / per_n;
            n_source = i;
            break;
        }
        for (std::size_t i = 0; i < builtin.params.size(); ++i) {
            const ParamSpec& param = builtin.params[i];
            if (param.kind != ArgKind::Array || param.length.any || param.length.defines_n) {
                continue;
            }
            const Expr& arg = *expr.operands[i];
            const int length = array_length(arg);
            const int needed = param.length.per_n * n.value_or(0) + param.length.extra;
            if (param.length.per_n != 0 && !n) {
                continue;
            }
            const bool fits = param.length.at_least ? length >= needed : length == needed;
            if (fits) {
                continue;
            }
            std::string rule = std::to_string(needed);
            if (param.length.per_n != 0) {
                rule = length_formula(param.length) + " = " + rule + " (N = " +
                       std::to_string(*n) + " from " + ordinal_argument(n_source) + ")";
            }
            sink_.error(arg.offset, ordinal_argument(i) + " of " + callee + " must have " +
                                        (param.length.at_least ? "at least " : "") + rule +
                                        " elements, but '" + arg.name + "' has " +
                                        std::to_string(length));
        }
    }

    void object_call(Expr& expr, const Object& callee) {
        const std::string what = "object '" + callee.name + "'";
        const std::size_t count = expr.operands.size();
        if (count != 2 && count != 3) {
            sink_.error(expr.offset, what + " takes 2 or 3 array arguments (x, a [, s]) but " +
                                         std::to_string(count) + " were given");
            return;
        }
        const int wanted[3] = {callee.x_length, callee.a_length, callee.s_length};
        const char* header[3] = {"x", "a", "s"};
        for (std::size_t i = 0; i < count; ++i) {
            Expr& arg = *expr.operands[i];
            if (!array_argument(arg, what, i)) {
                continue;
            }
            const int length = array_length(arg);
            if (length != wanted[i]) {
                sink_.error(arg.offset, ordinal_argument(i) + " of " + what + " must have " +
                                            std::to_string(wanted[i]) + " elements (its " +
                                            header[i] + "[" + std::to_string(wanted[i]) +
                                            "]), but '" + arg.name + "' has " +
                                            std::to_string(length));
            }
        }
        if (count == 2 && callee.s_length != 1) {
            sink_.error(expr.offset, what + " has s[" + std::to_string(callee.s_length) +
                                         "]: pass an s array of that size as third argument");
        }
    }

    Program& program_;
    Object& object_;
    int index_;
    DiagnosticSink& sink_;
    ObjectLayout layout_;
    std::map<std::string, int> arrays_;
    std::map<std::string, int> scalars_;
};

void check_object_names(const Program& program, DiagnosticSink& sink) {
    std::set<std::string> seen;
    for (const Object& object : program.objects) {
        if (object.name.empty()) {
            continue;
        }
        if (find_builtin(object.name) != nullptr) {
            sink.error(object.offset,
                       "'" + object.name + "' is a library function and cannot name an object");
        } else if (!seen.insert(object.name).second) {
            sink.error(object.offset, "object '" + object.name + "' is defined twice");
        }
    }
}

// What one evaluation of an object costs, its object calls included.
struct EvaluationCost {
    /// Object calls, at most k_max_object_calls + 1 (counting stops there).
    long long calls = 0;
    /// Deepest nesting of statements and expressions, through the objects it calls.
    int depth = 0;
    /// Deepest nesting of object calls (1 for an object that calls only built-ins).
    int call_nesting = 1;
    /// The object, or one it calls, was reported as over a limit.
    bool reported = false;
};

// Adds up the cost of one checked object from the costs of the objects before it.
class CostCounter {
  public:
    explicit CostCounter(const std::vector<EvaluationCost>& earlier) : earlier_(earlier) {}

    EvaluationCost run(const Object& object) {
        for (const StmtPtr& stmt : object.body) {
            statement(*stmt, 1);
        }
        return cost_;
    }

  private:
    void reach(int depth) { cost_.depth = std::max(cost_.depth, depth); }

    void statement(const Stmt& stmt, int depth) {
        reach(depth);
        for (const Expr* expr : {stmt.index.get(), stmt.value.get()}) {
            if (expr != nullptr) {
                expression(*expr, depth + 1);
            }
        }
        for (const std::vector<StmtPtr>* block : {&stmt.body, &stmt.orelse}) {
            for (const StmtPtr& inner : *block) {
                statement(*inner, depth + 1);
            }
        }
    }

    void expression(const Expr& expr, int depth) {
        reach(depth);
        if (expr.kind == ExprKind::Call && expr.builtin == nullptr && expr.callee >= 0) {
            const EvaluationCost& callee = earlier_[static_cast<std::size_t>(expr.callee)];
            cost_.reported = cost_.reported || callee.reported;
            cost_.calls = std::min(cost_.calls + 1 + callee.calls, k_max_object_calls + 1);
            cost_.call_nesting = std::max(cost_.call_nesting, 1 + callee.call_nesting);
            reach(depth + callee.depth);
        }
        for (const ExprPtr& operand : expr.operands) {
            expression(*operand, depth + 1);
        }
    }

    const std::vector<EvaluationCost>& earlier_;
    EvaluationCost cost_;
};

// Reports the objects whose evaluation makes too many object calls or nests too deeply. The
// objects calling a reported one are not reported again, so one cause gives one message.
void check_evaluation_costs(const Program& program, DiagnosticSink& sink) {
    std::vector<EvaluationCost> costs;
    for (const Object& object : program.objects) {
        EvaluationCost cost = CostCounter(costs).run(object);
        if (!cost.reported && cost.calls > k_max_object_calls) {
            sink.error(object.offset, "object '" + object.name + "' makes more than " +
                                          std::to_string(k_max_object_calls) +
                                          " object calls in one evaluation (the calls of the "
                                          "objects it calls included)");
            cost.reported = true;
        } else if (!cost.reported && cost.call_nesting > k_max_nesting) {
            sink.error(object.offset, "object '" + object.name + "' nests object calls more "
                                      "than " + std::to_string(k_max_nesting) + " deep");
            cost.reported = true;
        } else if (!cost.reported && cost.depth > k_max_evaluation_depth) {
            sink.error(object.offset, "object '" + object.name + "' nests too deeply through "
                                      "its object calls (more than " +
                                          std::to_string(k_max_evaluation_depth) +
                                          " levels of statements and expressions)");
            cost.reported = true;
        }
        costs.push_back(cost);
    }
}

} // namespace

std::vector<ObjectLayout> check(Program& program, DiagnosticSink& sink) {
    check_object_names(program, sink);
    std::vector<ObjectLayout> layouts;
    for (std::size_t i = 0; i < program.objects.size(); ++i) {
        layouts.push_back(ObjectChecker(program, static_cast<int>(i), sink).run());
    }
    if (!sink.has_errors()) {
        check_evaluation_costs(program, sink);
    }
    if (!sink.has_errors()) {
        for (std::size_t i = 0; i < program.objects.size(); ++i) {
            analyse_assignments(program.objects[i], layouts[i]);
        }
    }
    return layouts;
}

} // namespace hf
