#include "hf2glsl/glsl_emitter.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/glsl_library.hpp"
#include "hf2glsl/glsl_sources.hpp"
#include "hf2glsl/point_dependence.hpp"
#include "hf2glsl/tape/lower.hpp"

namespace hf {

namespace {

// GLSL reserves names containing "__"; such names get an escaped spelling and another prefix,
// so they cannot collide with the plain ones.
std::string mangle(const std::string& plain_prefix, const std::string& escaped_prefix,
                   const std::string& name) {
    if (name.find("__") == std::string::npos) {
        return plain_prefix + name;
    }
    std::string escaped;
    for (char c : name) {
        escaped += c == '_' ? std::string("_0") : std::string(1, c);
    }
    return escaped_prefix + escaped;
}

std::string float_literal(double value) {
    char text[40];
    std::snprintf(text, sizeof text, "%.9g", value);
    std::string out = text;
    if (out.find_first_of(".eEn") == std::string::npos) {
        out += ".0";
    }
    return out;
}

std::string object_function(const Object& object) { return mangle("hf_o_", "hf_w_", object.name); }

// The object's interval form (docs/interval.md): "hf_oi_" cannot collide with "hf_o_" + a name.
std::string object_interval_function(const Object& object) {
    return mangle("hf_oi_", "hf_wi_", object.name);
}

// Array lengths of a built-in call's array arguments, in parameter order.
std::vector<int> call_array_lengths(const Expr& call, const ObjectLayout& layout) {
    std::vector<int> lengths;
    for (std::size_t i = 0; i < call.operands.size(); ++i) {
        if (call.builtin->params[i].kind == ArgKind::Array) {
            lengths.push_back(
                layout.arrays[static_cast<std::size_t>(call.operands[i]->slot)].length);
        }
    }
    return lengths;
}

/// SharedArrays of a call (glsl_library.hpp): empty unless the function writes into an array
/// that is also passed as another argument.
std::vector<int> call_shared_arrays(const Expr& call) {
    const std::span<const ParamSpec> params = call.builtin->params;
    std::vector<int> shared(call.operands.size());
    bool any = false;
    for (std::size_t k = 0; k < shared.size(); ++k) {
        shared[k] = static_cast<int>(k);
        for (std::size_t i = 0; i < k && params[k].kind == ArgKind::Array; ++i) {
            if (params[i].kind == ArgKind::Array &&
                call.operands[i]->slot == call.operands[k]->slot) {
                shared[k] = static_cast<int>(i);
                any = any || params[i].mutated || params[k].mutated;
                break;
            }
        }
    }
    return any ? shared : std::vector<int>{};
}

bool is_template(const std::string& text) { return text.find("HF_SUFFIX") != std::string::npos; }

// "// requires: a.glsl, b.glsl" lines at the top of a library file.
std::vector<std::string> declared_requirements(const std::string& text) {
    std::vector<std::string> files;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        const std::string marker = "// requires:";
        if (line.rfind(marker, 0) != 0) {
            continue;
        }
        std::istringstream items(line.substr(marker.size()));
        std::string item;
        while (std::getline(items, item, ',')) {
            const auto begin = item.find_first_not_of(' ');
            const auto end = item.find_last_not_of(' ');
            if (begin != std::string::npos) {
                files.push_back(item.substr(begin, end - begin + 1));
            }
        }
    }
    return files;
}

std::vector<std::string> split_list(std::string_view list) {
    std::vector<std::string> items;
    std::string item;
    std::istringstream stream{std::string(list)};
    while (std::getline(stream, item, ',')) {
        const auto begin = item.find_first_not_of(' ');
        const auto end = item.find_last_not_of(' ');
        if (begin != std::string::npos) {
            items.push_back(item.substr(begin, end - begin + 1));
        }
    }
    return items;
}

// The library code a model needs: helper files (each once, dependencies first) and template
// instances (each signature once), in order of first use.
class LibraryCollector {
  public:
    /// The point form of `builtin` (or, with `interval`, its interval form) for these lengths.
    void use(const Builtin& builtin, const std::vector<int>& lengths, bool interval,
             const std::vector<int>& shared) {
        const std::string_view requires_list =
            interval ? builtin.glsl_interval_requires : builtin.glsl_requires;
        for (const std::string& file : split_list(requires_list)) {
            use_helper(file);
        }
        const std::string file(interval ? builtin.glsl_interval_file : builtin.glsl_file);
        const std::string text = glsl_library_file(file);
        if (!is_template(text)) {
            use_helper(file);
            return;
        }
        for (const std::string& required : declared_requirements(text)) {
            use_helper(required);
        }
        const std::string name = interval ? glsl_interval_instance_name(builtin, lengths, shared)
                                          : glsl_instance_name(builtin, lengths, shared);
        if (instances_seen_.insert(name).second) {
            instances_.push_back(interval ? glsl_interval_instance_text(builtin, lengths, shared)
                                          : glsl_instance_text(builtin, lengths, shared));
        }
    }

    std::string text() const {
        std::string out;
        for (const std::string& helper : helpers_) {
            out += glsl_library_file(helper);
            out += "\n";
        }
        for (const std::string& instance : instances_) {
            out += instance;
            out += "\n";
        }
        return out;
    }

  private:
    void use_helper(const std::string& file) {
        if (helpers_seen_.count(file) != 0) {
            return;
        }
        helpers_seen_.insert(file);
        for (const std::string& required : declared_requirements(glsl_library_file(file))) {
            use_helper(required);
        }
        helpers_.push_back(file);
    }

    std::vector<std::string> helpers_;
    std::set<std::string> helpers_seen_;
    std::vector<std::string> instances_;
    std::set<std::string> instances_seen_;
};

// Whole-array arguments of built-in calls that are the same constants at every evaluation
// (tape::constant_array_arguments): passed as GLSL constants, so that the code filling the
// array (a loop over constants, writing with computed indices into an array in every lane's
// memory on llvmpipe, its "assigned" flags and their check) is dead in the shader.
using ConstantArguments = std::map<tape::CallArgument, std::vector<double>>;

// Emits one object as a GLSL function: its point form (float values), or with `interval` its
// interval form (vec2 intervals, the operators of interval_core.glsl, docs/interval.md).
class ObjectEmitter {
  public:
    ObjectEmitter(const CheckedProgram& program, int index, LibraryCollector& library,
                  bool interval, const ConstantArguments& constant_arguments)
        : program_(program), object_(program.program.objects[static_cast<std::size_t>(index)]),
          layout_(program.layouts[static_cast<std::size_t>(index)]), library_(library),
          constant_arguments_(constant_arguments), interval_(interval),
          is_main_(index == program.main_object), type_(interval ? "vec2" : "float"),
          dependence_(object_, layout_), constant_arrays_(find_constant_arrays(object_, layout_)) {}

    /// The object's function; its lines' source offsets are appended to `line_offsets`.
    std::string run(std::vector<std::size_t>& line_offsets) {
        line_offsets_ = &line_offsets;
        source_offset_ = object_.offset;
        const std::string name =
            interval_ ? object_interval_function(object_) : object_function(object_);
        // The main object's point form hands its s back (hf_model_attributes); objects called
        // from others get a copy, as in the reference (docs/semantics-attributes.md).
        const bool gives_s = !interval_ && object_.has_s && is_main_;
        line(0, type_ + " " + name + "(" + type_ + " hf_x[" + std::to_string(object_.x_length) +
                    "], " + type_ + " hf_a[" + std::to_string(object_.a_length) + "], " +
                    (gives_s ? "inout " : "") + type_ + " hf_s[" +
                    std::to_string(object_.s_length) + "]) {");
        declare_locals();
        const std::size_t last = object_.body.size() - 1;
        for (std::size_t i = 0; i < last; ++i) {
            statement(*object_.body[i], 1);
        }
        source_offset_ = object_.body[last]->offset;
        const Expr& result = *object_.body[last]->value;
        line(1, "return " + value_of(result, 1) + ";");
        source_offset_ = object_.end_offset;
        line(0, "}");
        return out_.str();
    }

  private:
    // ---- names ---------------------------------------------------------------------------

    const ArraySlot& array(int slot) const {
        return layout_.arrays[static_cast<std::size_t>(slot)];
    }
    std::string array_name(int slot) const {
        switch (slot) {
        case k_slot_x:
            return "hf_x";
        case k_slot_a:
            return "hf_a";
        case k_slot_s:
            return "hf_s";
        default:
            break;
        }
        const auto version = constant_versions_.find(slot);
        if (constant_arrays_.count(slot) != 0) {
            // Every read follows a list (the array is not tracked).
            return constant_array_name(
                slot, version == constant_versions_.end() ? 0 : std::max(version->second - 1, 0));
        }
        return mangle("v_", "w_", array(slot).name);
    }
    std::string array_flags(int slot) const { return mangle("d_", "e_", array(slot).name); }
    std::string scalar_name(int slot) const {
        return mangle("v_", "w_", layout_.scalars[static_cast<std::size_t>(slot)].name);
    }
    std::string scalar_flag(int slot) const {
        return mangle("d_", "e_", layout_.scalars[static_cast<std::size_t>(slot)].name);
    }
    bool scalar_tracked(int slot) const {
        return layout_.scalars[static_cast<std::size_t>(slot)].tracked;
    }

    // One line of output (`text` holds no newline), made from the source at source_offset_.
    void line(int depth, const std::string& text) {
        out_ << std::string(static_cast<std::size_t>(depth) * 4, ' ') << text << "\n";
        line_offsets_->push_back(source_offset_);
    }

    std::string temporary() { return "t" + std::to_string(++temporaries_); }

    // A number as a value of this form.
    std::string literal(double value) const {
        return interval_ ? "vec2(" + float_literal(value) + ")" : float_literal(value);
    }
    const char* index_function() const { return interval_ ? "hf_iv_index" : "hf_index"; }
    const char* unassigned() const { return interval_ ? "hf_iv_unassigned()" : "hf_unassigned()"; }
    const char* truthy() const { return interval_ ? "hf_iv_truthy" : "hf_truthy"; }
    // What ends a loop: a failure, or (intervals) giving up.
    const char* stop() const { return interval_ ? "hf_failed || hf_gave_up" : "hf_failed"; }

    // The local arrays written only by lists at the top level of the body (no element
    // assignment, no built-in writing into them, none in a branch or loop), whose reads all see
    // assigned elements (not tracked): each list is emitted as a GLSL constant, and a read
    // names the one of the last list before it. llvmpipe keeps a local array in memory of
    // every lane, so zeroing and filling one at each evaluation (the 64 centres of an
    // hfBlobby: 640 stores) cost more than the model's arithmetic.
    using ConstantArrays = std::map<int, std::vector<const Stmt*>>;
    static ConstantArrays find_constant_arrays(const Object& object, const ObjectLayout& layout) {
        std::map<int, int> writes;
        count_array_writes(object.body, writes);
        ConstantArrays lists;
        std::set<int> refused;
        for (const StmtPtr& stmt : object.body) {
            if (stmt->kind != StmtKind::AssignList || stmt->slot <= k_slot_s) {
                continue;
            }
            const ArraySlot& slot = layout.arrays[static_cast<std::size_t>(stmt->slot)];
            if (slot.tracked || stmt->list.size() != static_cast<std::size_t>(slot.length)) {
                refused.insert(stmt->slot);
            }
            lists[stmt->slot].push_back(stmt.get());
        }
        ConstantArrays constant;
        for (auto& [slot, versions] : lists) {
            if (refused.count(slot) == 0 && writes[slot] == static_cast<int>(versions.size())) {
                constant[slot] = std::move(versions);
            }
        }
        return constant;
    }
    static void count_array_writes(const Expr& expr, std::map<int, int>& writes) {
        for (std::size_t k = 0; k < expr.operands.size(); ++k) {
            const Expr& operand = *expr.operands[k];
            if (expr.builtin != nullptr && k < expr.builtin->params.size() &&
                expr.builtin->params[k].mutated && operand.kind == ExprKind::Name &&
                operand.symbol == SymbolKind::Array) {
                ++writes[operand.slot];
            }
            count_array_writes(operand, writes);
        }
    }
    static void count_array_writes(const std::vector<StmtPtr>& body, std::map<int, int>& writes) {
        for (const StmtPtr& stmt : body) {
            if (stmt->kind == StmtKind::AssignElement || stmt->kind == StmtKind::AssignList) {
                ++writes[stmt->slot];
            }
            for (const Expr* expr : {stmt->index.get(), stmt->value.get()}) {
                if (expr != nullptr) {
                    count_array_writes(*expr, writes);
                }
            }
            count_array_writes(stmt->body, writes);
            count_array_writes(stmt->orelse, writes);
        }
    }
    // The name of version `version` of a constant array: "k<version>_" cannot begin any
    // other name of the emitted code.
    std::string constant_array_name(int slot, int version) const {
        const std::string k = std::to_string(version);
        return mangle("k" + k + "_", "q" + k + "_", array(slot).name);
    }
    // A constant array's value: the list (the checker makes it as long as the array).
    std::string constant_array_value(int slot, const Stmt& list) const {
        std::string value = type_ + "[" + std::to_string(array(slot).length) + "](";
        for (std::size_t i = 0; i < list.list.size(); ++i) {
            value += (i > 0 ? ", " : "") + literal(list.list[i]);
        }
        return value + ")";
    }

    void declare_locals() {
        for (std::size_t slot = 0; slot < layout_.scalars.size(); ++slot) {
            line(1, type_ + " " + scalar_name(static_cast<int>(slot)) + " = " + literal(0.0) + ";");
            if (layout_.scalars[slot].tracked) {
                line(1, "bool " + scalar_flag(static_cast<int>(slot)) + " = false;");
            }
        }
        for (std::size_t slot = k_slot_s + 1; slot < layout_.arrays.size(); ++slot) {
            const ArraySlot& local = layout_.arrays[slot];
            const std::string length = std::to_string(local.length);
            const int index = static_cast<int>(slot);
            const auto constant = constant_arrays_.find(index);
            if (constant != constant_arrays_.end()) {
                for (std::size_t k = 0; k < constant->second.size(); ++k) {
                    line(1, "const " + type_ + " " +
                                constant_array_name(index, static_cast<int>(k)) + "[" + length +
                                "] = " + constant_array_value(index, *constant->second[k]) + ";");
                }
                continue;
            }
            line(1, type_ + " " + array_name(index) + "[" + length + "];");
            if (local.tracked) {
                line(1, "bool " + array_flags(index) + "[" + length + "];");
            }
            // Arrays start zeroed so no path can observe undefined GLSL values.
            std::string body = array_name(index) + "[k] = " + literal(0.0) + ";";
            if (local.tracked) {
                body += " " + array_flags(index) + "[k] = false;";
            }
            line(1, "for (int k = 0; k < " + length + "; ++k) { " + body + " }");
        }
    }

    // ---- statements ----------------------------------------------------------------------

    void statements(const std::vector<StmtPtr>& body, int depth) {
        for (const StmtPtr& stmt : body) {
            statement(*stmt, depth);
        }
    }

    void statement(const Stmt& stmt, int depth) {
        source_offset_ = stmt.offset;
        switch (stmt.kind) {
        case StmtKind::Assign:
            line(depth, scalar_name(stmt.slot) + " = " + value_of(*stmt.value, depth) + ";");
            if (scalar_tracked(stmt.slot)) {
                line(depth, scalar_flag(stmt.slot) + " = true;");
            }
            return;
        case StmtKind::AssignElement: {
            const std::string value = value_of(*stmt.value, depth);
            std::string index;
            if (stmt.has_constant_index) {
                index = std::to_string(stmt.constant_index);
            } else {
                index = "i" + std::to_string(++temporaries_);
                line(depth, "int " + index + " = " + index_function() + "(" +
                                value_of(*stmt.index, depth) + ", " +
                                std::to_string(array(stmt.slot).length) + ");");
            }
            line(depth, array_name(stmt.slot) + "[" + index + "] = " + value + ";");
            if (array(stmt.slot).tracked) {
                line(depth, array_flags(stmt.slot) + "[" + index + "] = true;");
            }
            return;
        }
        case StmtKind::AssignList: {
            if (constant_arrays_.count(stmt.slot) != 0) {
                ++constant_versions_[stmt.slot]; // declared with its value (declare_locals)
                return;
            }
            for (std::size_t i = 0; i < stmt.list.size(); ++i) {
                line(depth, array_name(stmt.slot) + "[" + std::to_string(i) +
                                "] = " + literal(stmt.list[i]) + ";");
            }
            if (array(stmt.slot).tracked) {
                line(depth, "for (int k = 0; k < " + std::to_string(stmt.list.size()) +
                                "; ++k) { " + array_flags(stmt.slot) + "[k] = true; }");
            }
            return;
        }
        case StmtKind::If:
            if (interval_ && dependence_.depends(*stmt.value)) {
                interval_if(stmt, depth);
                return;
            }
            line(depth,
                 std::string("if (") + truthy() + "(" + value_of(*stmt.value, depth) + ")) {");
            statements(stmt.body, depth + 1);
            if (stmt.has_else) {
                source_offset_ = stmt.offset;
                line(depth, "} else {");
                statements(stmt.orelse, depth + 1);
            }
            source_offset_ = stmt.offset;
            line(depth, "}");
            return;
        case StmtKind::While:
            line(depth, "for (;;) {");
            line(depth + 1, std::string("if (!") + truthy() + "(" +
                                value_of(*stmt.value, depth + 1) + ") || " + stop() + ") break;");
            line(depth + 1, "if (hf_loop_budget <= 0) { hf_fail(); break; }");
            line(depth + 1, "--hf_loop_budget;");
            statements(stmt.body, depth + 1);
            source_offset_ = stmt.offset;
            line(depth + 1, std::string("if (") + stop() + ") break;");
            line(depth, "}");
            return;
        }
    }

    // An `if` of the interval form (twin: Frames::both_branches in evaluator.cpp): where the
    // condition differs within the box, both branches run from the same state and the states
    // are joined (hulls; assigned where either assigned; a branch that fails for every point
    // leaves the other's state; the smaller loop budget).
    void interval_if(const Stmt& stmt, int depth) {
        const std::string id = std::to_string(++temporaries_);
        const std::string truth = "b" + id;
        line(depth, "int " + truth + " = hf_iv_truth(" + value_of(*stmt.value, depth) + ");");
        const std::vector<StateVariable> state = state_variables(stmt);
        const std::string before = "p" + id + "_";
        const std::string taken = "q" + id + "_";
        save_state(state, before, depth);
        line(depth, "if (" + truth + " != 0) {");
        statements(stmt.body, depth + 1);
        source_offset_ = stmt.offset;
        line(depth, "}");
        save_state(state, taken, depth);
        line(depth, "if (" + truth + " < 0) {");
        restore_state(state, before, depth + 1);
        line(depth, "}");
        line(depth, "if (" + truth + " != 1) {");
        statements(stmt.orelse, depth + 1);
        source_offset_ = stmt.offset;
        line(depth, "}");
        line(depth, "if (" + truth + " < 0) {");
        line(depth + 1, "hf_loop_budget = min(hf_loop_budget, " + taken + "budget);");
        line(depth + 1, "if (hf_failed && !" + taken + "failed) {");
        restore_state(state, taken, depth + 2);
        line(depth + 1, "} else if (!hf_failed && !" + taken + "failed) {");
        join_state(state, taken, depth + 2);
        line(depth + 1, "}");
        line(depth, "}");
    }

    // A variable of the object, as (value name, flag name or "", length or 0 for a scalar).
    struct StateVariable {
        std::string value;
        std::string flag;
        int length;
    };

    // The scalars and arrays that `body` may write: assignments, and the arrays passed to
    // built-ins that write into them (objects get copies of their arrays).
    struct Written {
        std::set<int> scalars;
        std::set<int> arrays;
    };
    static void collect_written(const Expr& expr, Written& written) {
        for (std::size_t k = 0; k < expr.operands.size(); ++k) {
            const Expr& operand = *expr.operands[k];
            if (expr.builtin != nullptr && k < expr.builtin->params.size() &&
                expr.builtin->params[k].mutated && operand.kind == ExprKind::Name &&
                operand.symbol == SymbolKind::Array) {
                written.arrays.insert(operand.slot);
            }
            collect_written(operand, written);
        }
    }
    static void collect_written(const std::vector<StmtPtr>& body, Written& written) {
        for (const StmtPtr& stmt : body) {
            if (stmt->kind == StmtKind::Assign) {
                written.scalars.insert(stmt->slot);
            } else if (stmt->kind == StmtKind::AssignElement ||
                       stmt->kind == StmtKind::AssignList) {
                written.arrays.insert(stmt->slot);
            }
            for (const Expr* expr : {stmt->index.get(), stmt->value.get()}) {
                if (expr != nullptr) {
                    collect_written(*expr, written);
                }
            }
            collect_written(stmt->body, written);
            collect_written(stmt->orelse, written);
        }
    }

    std::vector<StateVariable> state_variables(const Stmt& stmt) const {
        Written written;
        collect_written(stmt.body, written);
        collect_written(stmt.orelse, written);
        std::vector<StateVariable> out;
        for (const int slot : written.scalars) {
            out.push_back(
                {scalar_name(slot), scalar_tracked(slot) ? scalar_flag(slot) : std::string(), 0});
        }
        for (const int slot : written.arrays) {
            const ArraySlot& a = array(slot);
            out.push_back({array_name(slot),
                           slot > k_slot_s && a.tracked ? array_flags(slot) : std::string(),
                           slot == k_slot_x   ? object_.x_length
                           : slot == k_slot_a ? object_.a_length
                           : slot == k_slot_s ? object_.s_length
                                              : a.length});
        }
        return out;
    }

    // Copies of the variables the branches write (and their flags), hf_failed and the loop
    // budget, named `prefix`...
    void save_state(const std::vector<StateVariable>& state, const std::string& prefix, int depth) {
        for (const StateVariable& v : state) {
            const std::string size = v.length > 0 ? "[" + std::to_string(v.length) + "]" : "";
            line(depth, type_ + " " + prefix + v.value + size + " = " + v.value + ";");
            if (!v.flag.empty()) {
                line(depth, "bool " + prefix + v.flag + size + " = " + v.flag + ";");
            }
        }
        line(depth, "bool " + prefix + "failed = hf_failed;");
        line(depth, "int " + prefix + "budget = hf_loop_budget;");
    }

    void restore_state(const std::vector<StateVariable>& state, const std::string& prefix,
                       int depth) {
        for (const StateVariable& v : state) {
            line(depth, v.value + " = " + prefix + v.value + ";");
            if (!v.flag.empty()) {
                line(depth, v.flag + " = " + prefix + v.flag + ";");
            }
        }
        line(depth, "hf_failed = " + prefix + "failed;");
        line(depth, "hf_loop_budget = " + prefix + "budget;");
    }

    // Each variable joined with its copy `prefix`...: the hull where both assigned it, the copy
    // where only the copy's branch did.
    void join_state(const std::vector<StateVariable>& state, const std::string& prefix, int depth) {
        for (const StateVariable& v : state) {
            const std::string k = v.length > 0 ? "[k]" : "";
            std::string join;
            if (v.flag.empty()) {
                join = v.value + k + " = hf_iv_hull(" + prefix + v.value + k + ", " + v.value + k +
                       ");";
            } else {
                join = "if (" + prefix + v.flag + k + " && " + v.flag + k + ") { " + v.value + k +
                       " = hf_iv_hull(" + prefix + v.value + k + ", " + v.value + k +
                       "); } else if (" + prefix + v.flag + k + ") { " + v.value + k + " = " +
                       prefix + v.value + k + "; " + v.flag + k + " = true; }";
            }
            if (v.length > 0) {
                line(depth,
                     "for (int k = 0; k < " + std::to_string(v.length) + "; ++k) { " + join + " }");
            } else {
                line(depth, join);
            }
        }
    }

    // ---- expressions ---------------------------------------------------------------------

    // GLSL text for `expr`'s value. Temporaries it needs are emitted first, at `depth`.
    // Statements whose evaluation order is observable (a call that writes into an array, a
    // checked read with a computed index, a whole-array check) are emitted as a sequence of
    // temporaries in the reference's right-to-left order; all others as one nested expression.
    std::string value_of(const Expr& expr, int depth) {
        linear_ = needs_sequencing(expr);
        return emit(expr, depth);
    }

    bool needs_sequencing(const Expr& expr) const {
        if (expr.kind == ExprKind::Call && expr.builtin != nullptr) {
            for (const ParamSpec& param : expr.builtin->params) {
                if (param.mutated) {
                    return true;
                }
            }
        }
        if (expr.kind == ExprKind::Element && expr.needs_init_check && !expr.has_constant_index) {
            return true;
        }
        if (expr.kind == ExprKind::Name && expr.symbol == SymbolKind::Array &&
            expr.needs_init_check) {
            return true;
        }
        for (const ExprPtr& operand : expr.operands) {
            if (needs_sequencing(*operand)) {
                return true;
            }
        }
        return false;
    }

    // In sequencing mode a computed value goes into a temporary; otherwise it stays inline.
    [[gnu::noinline]] std::string settle(const std::string& text, int depth) {
        if (!linear_) {
            return text;
        }
        const std::string name = temporary();
        line(depth, type_ + " " + name + " = " + text + ";");
        return name;
    }

    // The recursion goes as deep as the tree (k_max_expression_height levels), so each case is a
    // function of its own, kept out of line: a level's stack frame then holds only what its case
    // needs. With every case inlined, an ASan build's frame was 5.5 KB and a chain of 2000
    // operators overflowed the stack.
    std::string emit(const Expr& expr, int depth) {
        switch (expr.kind) {
        case ExprKind::Number:
            return number_literal(expr);
        case ExprKind::Name:
            return scalar_read(expr);
        case ExprKind::Element:
            return element_read(expr, depth);
        case ExprKind::Unary:
            return unary_value(expr, depth);
        case ExprKind::Binary:
            return binary_value(expr, depth);
        case ExprKind::Call:
            return expr.builtin != nullptr ? builtin_call(expr, depth) : object_call(expr, depth);
        case ExprKind::String:
            break;
        }
        return "0.0";
    }

    [[gnu::noinline]] std::string number_literal(const Expr& expr) const {
        return literal(expr.number);
    }

    [[gnu::noinline]] std::string unary_value(const Expr& expr, int depth) {
        const std::string operand = emit(*expr.operands[0], depth);
        return settle(interval_ ? interval_unary(expr.unary_op, operand)
                                : unary(expr.unary_op, operand),
                      depth);
    }

    [[gnu::noinline]] std::string binary_value(const Expr& expr, int depth) {
        // e * e of one expression without side effects: its interval is a square.
        if (interval_ && expr.is_square) {
            return settle("hf_iv_square(" + emit(*expr.operands[0], depth) + ")", depth);
        }
        const std::string right = emit(*expr.operands[1], depth);
        const std::string left = emit(*expr.operands[0], depth);
        return settle(interval_ ? interval_binary(expr.binary_op, left, right)
                                : binary(expr.binary_op, left, right),
                      depth);
    }

    [[gnu::noinline]] std::string scalar_read(const Expr& expr) {
        const std::string name = scalar_name(expr.slot);
        if (!expr.needs_init_check) {
            return name;
        }
        return "(" + scalar_flag(expr.slot) + " ? " + name + " : " + unassigned() + ")";
    }

    [[gnu::noinline]] std::string element_read(const Expr& expr, int depth) {
        const std::string name = array_name(expr.slot);
        if (expr.has_constant_index) {
            const std::string at = "[" + std::to_string(expr.constant_index) + "]";
            if (!expr.needs_init_check) {
                return settle(name + at, depth);
            }
            return settle("(" + array_flags(expr.slot) + at + " ? " + name + at + " : " +
                              unassigned() + ")",
                          depth);
        }
        const std::string index_value = emit(*expr.operands[0], depth);
        const std::string length = std::to_string(array(expr.slot).length);
        if (!expr.needs_init_check) {
            return settle(name + "[" + index_function() + "(" + index_value + ", " + length + ")]",
                          depth);
        }
        // Sequencing mode is on here (needs_sequencing), so the index has its own variable.
        const std::string index = "i" + std::to_string(++temporaries_);
        line(depth,
             "int " + index + " = " + index_function() + "(" + index_value + ", " + length + ");");
        return settle("(" + array_flags(expr.slot) + "[" + index + "] ? " + name + "[" + index +
                          "] : " + unassigned() + ")",
                      depth);
    }

    [[gnu::noinline]] static std::string unary(UnaryOp op, const std::string& operand) {
        switch (op) {
        case UnaryOp::Plus:
            return operand;
        case UnaryOp::Minus:
        case UnaryOp::Negate:
            return "(-" + operand + ")";
        case UnaryOp::Not:
            return "(hf_truthy(" + operand + ") ? 0.0 : 1.0)";
        }
        return operand;
    }

    [[gnu::noinline]] static std::string binary(BinaryOp op, const std::string& left,
                                                const std::string& right) {
        auto infix = [&](const char* symbol) {
            return "(" + left + " " + symbol + " " + right + ")";
        };
        auto call = [&](const char* name) {
            return std::string(name) + "(" + left + ", " + right + ")";
        };
        auto compare = [&](const char* symbol) {
            return "(" + left + " " + symbol + " " + right + " ? 1.0 : 0.0)";
        };
        switch (op) {
        case BinaryOp::Add:
            return infix("+");
        case BinaryOp::Subtract:
            return infix("-");
        case BinaryOp::Multiply:
            return infix("*");
        case BinaryOp::Divide:
            return call("hf_divide");
        case BinaryOp::Power:
            return call("hf_power");
        case BinaryOp::Union:
            return call("hf_set_union");
        case BinaryOp::Intersection:
        case BinaryOp::Product:
            return call("hf_set_intersection");
        case BinaryOp::Difference:
            return call("hf_set_subtraction");
        case BinaryOp::Less:
            return compare("<");
        case BinaryOp::Greater:
            return compare(">");
        case BinaryOp::LessEqual:
            return compare("<=");
        case BinaryOp::GreaterEqual:
            return compare(">=");
        case BinaryOp::Equal:
            return call("hf_equal");
        case BinaryOp::NotEqual:
            return call("hf_not_equal");
        case BinaryOp::And:
            return "(hf_truthy(" + left + ") && hf_truthy(" + right + ") ? 1.0 : 0.0)";
        case BinaryOp::Or:
            return "(hf_truthy(" + left + ") || hf_truthy(" + right + ") ? 1.0 : 0.0)";
        }
        return left;
    }

    [[gnu::noinline]] static std::string interval_unary(UnaryOp op, const std::string& operand) {
        switch (op) {
        case UnaryOp::Plus:
            return operand;
        case UnaryOp::Minus:
        case UnaryOp::Negate:
            return "hf_iv_neg(" + operand + ")";
        case UnaryOp::Not:
            return "hf_iv_not(" + operand + ")";
        }
        return operand;
    }

    [[gnu::noinline]] static std::string interval_binary(BinaryOp op, const std::string& left,
                                                         const std::string& right) {
        auto call = [&](const char* name) {
            return std::string(name) + "(" + left + ", " + right + ")";
        };
        auto swapped = [&](const char* name) {
            return std::string(name) + "(" + right + ", " + left + ")";
        };
        switch (op) {
        case BinaryOp::Add:
            return call("hf_iv_add");
        case BinaryOp::Subtract:
            return call("hf_iv_sub");
        case BinaryOp::Multiply:
            return call("hf_iv_mul");
        case BinaryOp::Divide:
            return call("hf_iv_divide");
        case BinaryOp::Power:
            return call("hf_iv_power");
        case BinaryOp::Union:
            return call("hf_iv_set_union");
        case BinaryOp::Intersection:
        case BinaryOp::Product:
            return call("hf_iv_set_intersection");
        case BinaryOp::Difference:
            return call("hf_iv_set_subtraction");
        case BinaryOp::Less:
            return call("hf_iv_less");
        case BinaryOp::Greater:
            return swapped("hf_iv_less");
        case BinaryOp::LessEqual:
            return call("hf_iv_less_equal");
        case BinaryOp::GreaterEqual:
            return swapped("hf_iv_less_equal");
        case BinaryOp::Equal:
            return call("hf_iv_equal");
        case BinaryOp::NotEqual:
            return call("hf_iv_not_equal");
        case BinaryOp::And:
            return call("hf_iv_and");
        case BinaryOp::Or:
            return call("hf_iv_or");
        }
        return left;
    }

    // The GLSL argument for a whole-array argument, checking it is completely assigned first.
    std::string array_argument(const Expr& arg, int depth) {
        if (arg.needs_init_check) {
            line(depth, "for (int k = 0; k < " + std::to_string(array(arg.slot).length) +
                            "; ++k) { if (!" + array_flags(arg.slot) + "[k]) hf_fail(); }");
        }
        return array_name(arg.slot);
    }

    // A GLSL constant holding `values`, declared on a line of its own: "kc<n>" begins no other
    // name of the emitted code.
    std::string constant_argument(const std::vector<double>& values, int depth) {
        const std::string name = "kc" + std::to_string(++temporaries_);
        const std::string length = std::to_string(values.size());
        std::string value;
        for (std::size_t i = 0; i < values.size(); ++i) {
            value += (i > 0 ? ", " : "") + literal(values[i]);
        }
        line(depth, "const " + type_ + " " + name + "[" + length + "] = " + type_ + "[" + length +
                        "](" + value + ");");
        return name;
    }

    [[gnu::noinline]] std::string builtin_call(const Expr& expr, int depth) {
        const Builtin& builtin = *expr.builtin;
        const std::vector<int> lengths = call_array_lengths(expr, layout_);
        if (interval_ && builtin.glsl_interval_file.empty()) {
            // No interval form: the whole evaluation gives up (its arguments do not matter).
            return settle("hf_iv_no_form()", depth);
        }
        const std::vector<int> shared = call_shared_arrays(expr);
        library_.use(builtin, lengths, interval_, shared);
        std::vector<std::string> args(expr.operands.size());
        for (std::size_t k = expr.operands.size(); k-- > 0;) {
            const Expr& arg = *expr.operands[k];
            const auto constant = constant_arguments_.find({&expr, k});
            if (constant != constant_arguments_.end() && shared.empty()) {
                args[k] = constant_argument(constant->second, depth);
            } else {
                args[k] = builtin.params[k].kind == ArgKind::Array ? array_argument(arg, depth)
                                                                   : emit(arg, depth);
            }
        }
        std::string text = (interval_ ? glsl_interval_instance_name(builtin, lengths, shared)
                                      : glsl_instance_name(builtin, lengths, shared)) +
                           "(";
        bool first = true;
        for (std::size_t k = 0; k < args.size(); ++k) {
            if (shared.empty() || shared[k] == static_cast<int>(k)) {
                text += (first ? "" : ", ") + args[k];
                first = false;
            }
        }
        return settle(text + ")", depth);
    }

    [[gnu::noinline]] std::string object_call(const Expr& expr, int depth) {
        const Object& callee = program_.program.objects[static_cast<std::size_t>(expr.callee)];
        std::vector<std::string> args(expr.operands.size());
        for (std::size_t k = expr.operands.size(); k-- > 0;) {
            args[k] = array_argument(*expr.operands[k], depth);
        }
        if (args.size() == 2) {
            args.push_back(type_ + "[1](" + literal(0.0) + ")");
        }
        const std::string name =
            interval_ ? object_interval_function(callee) : object_function(callee);
        return settle(name + "(" + args[0] + ", " + args[1] + ", " + args[2] + ")", depth);
    }

    const CheckedProgram& program_;
    const Object& object_;
    const ObjectLayout& layout_;
    LibraryCollector& library_;
    const ConstantArguments& constant_arguments_;
    const bool interval_;
    const bool is_main_;
    const std::string type_;
    const PointDependence dependence_;
    const ConstantArrays constant_arrays_;
    /// Lists of each constant array emitted so far: a read names version count - 1.
    std::map<int, int> constant_versions_;
    std::ostringstream out_;
    std::vector<std::size_t>* line_offsets_ = nullptr;
    std::size_t source_offset_ = 0;
    int temporaries_ = 0;
    bool linear_ = false;
};

/// The number of lines of `text` (each ends with a newline).
std::size_t count_lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The body of a point entry: the failure flag and loop budget reset, x from p, s (a local
// unless `s_is_parameter`) zeroed, the main object's value or NaN where it failed.
std::string point_entry_body(const Object& main, bool s_is_parameter) {
    std::ostringstream out;
    out << "    hf_failed = false;\n"
        << "    hf_loop_budget = HF_LOOP_CAP;\n"
        << "    float x[" << main.x_length << "];\n";
    const char* axes = "xyz";
    for (int i = 0; i < main.x_length; ++i) {
        out << "    x[" << i << "] = " << (i < 3 ? std::string("p.") + axes[i] : "0.0") << ";\n";
    }
    if (!s_is_parameter) {
        out << "    float s[" << main.s_length << "];\n";
    }
    out << "    for (int k = 0; k < " << main.s_length << "; ++k) { s[k] = 0.0; }\n"
        << "    float f = " << object_function(main) << "(x, u_a, s);\n"
        << "    return hf_failed ? hf_nan() : f;\n";
    return out.str();
}

// hf_model_attributes, for an object with s: its value, and in `s` its s as
// Evaluator::attributes() gives it (zeroed before the call, then what the object wrote).
std::string attributes_entry(const Object& main) {
    std::ostringstream out;
    out << "\n#define HF_S_LENGTH " << main.s_length << "\n\n"
        << "float hf_model_attributes(vec3 p, out float s[HF_S_LENGTH]) {\n"
        << point_entry_body(main, true) << "}\n";
    return out.str();
}

std::string model_entry(const Object& main) {
    std::ostringstream out;
    const char* axes = "xyz";
    out << "uniform float u_a[" << main.a_length << "];\n\n"
        << "float hf_model(vec3 p) {\n"
        << point_entry_body(main, false) << "}\n\n"
        << "vec2 hf_model_interval(vec3 box_min, vec3 box_max) {\n"
        << "    hf_failed = false;\n"
        << "    hf_gave_up = false;\n"
        << "    hf_loop_budget = HF_LOOP_CAP;\n"
        << "    vec2 x[" << main.x_length << "];\n";
    // The box is widened by a rounding step, so that no value computed from it is a single
    // number: those are the constants, which interval_core.glsl computes unwidened.
    for (int i = 0; i < main.x_length; ++i) {
        const std::string lo = std::string("box_min.") + (i < 3 ? axes[i] : 'x');
        const std::string hi = std::string("box_max.") + (i < 3 ? axes[i] : 'x');
        out << "    x[" << i << "] = "
            << (i < 3 ? "vec2(hf_iv_lo(" + lo + ", abs(" + lo + ")), hf_iv_hi(" + hi + ", abs(" +
                            hi + ")))"
                      : std::string("vec2(0.0)"))
            << ";\n";
    }
    out << "    vec2 a[" << main.a_length << "];\n"
        << "    for (int k = 0; k < " << main.a_length << "; ++k) { a[k] = vec2(u_a[k]); }\n"
        << "    vec2 s[" << main.s_length << "];\n"
        << "    for (int k = 0; k < " << main.s_length << "; ++k) { s[k] = vec2(0.0); }\n"
        << "    vec2 f = " << object_interval_function(main) << "(x, a, s);\n"
        << "    if (hf_gave_up) {\n"
        << "        return vec2(-hf_inf(), hf_inf());\n"
        << "    }\n"
        << "    if (hf_failed) {\n"
        << "        return vec2(-hf_inf());\n"
        << "    }\n"
        << "    // The operations keep bounds finite (an infinite constant is the largest float):\n"
        << "    // beyond HF_IV_HUGE a bound stands for infinity.\n"
        << "    return vec2(f.x <= -HF_IV_HUGE ? -hf_inf() : f.x, f.y >= HF_IV_HUGE ? hf_inf() : "
           "f.y);\n"
        << "}\n";
    if (main.has_s) {
        out << attributes_entry(main);
    }
    return out.str();
}

} // namespace

GlslText emit_glsl(const CheckedProgram& program) {
    LibraryCollector library;
    std::string objects;
    std::vector<std::size_t> object_offsets;
    const ConstantArguments constant_arguments = tape::constant_array_arguments(program);
    for (int i = 0; i <= program.main_object; ++i) {
        objects +=
            ObjectEmitter(program, i, library, false, constant_arguments).run(object_offsets) +
            "\n";
        object_offsets.push_back(k_no_source_offset);
    }
    for (int i = 0; i <= program.main_object; ++i) {
        objects +=
            ObjectEmitter(program, i, library, true, constant_arguments).run(object_offsets) + "\n";
        object_offsets.push_back(k_no_source_offset);
    }
    const Object& main = program.program.objects[static_cast<std::size_t>(program.main_object)];
    GlslText out;
    out.text = "// Generated by hf2glsl from " + program.source.name + ", object '" + main.name +
               "'. Do not edit.\n\n";
    out.text += glsl_source("library/core.glsl");
    out.text += "\n";
    out.text += glsl_source("library/interval_core.glsl");
    out.text += "\n";
    out.text += library.text();
    out.line_offsets.assign(count_lines(out.text), k_no_source_offset);
    out.text += objects;
    out.line_offsets.insert(out.line_offsets.end(), object_offsets.begin(), object_offsets.end());
    const std::string entry = model_entry(main);
    out.text += entry;
    out.line_offsets.insert(out.line_offsets.end(), count_lines(entry), main.offset);
    return out;
}

} // namespace hf
