#include <cstdio>

#include "hf2glsl/ast.hpp"

namespace hf {

namespace {

std::string_view unary_name(UnaryOp op) {
    switch (op) {
    case UnaryOp::Plus: return "+";
    case UnaryOp::Minus: return "-";
    case UnaryOp::Negate: return "~";
    case UnaryOp::Not: return "not";
    }
    return "?";
}

std::string_view binary_name(BinaryOp op) {
    switch (op) {
    case BinaryOp::Add: return "+";
    case BinaryOp::Subtract: return "-";
    case BinaryOp::Multiply: return "*";
    case BinaryOp::Divide: return "/";
    case BinaryOp::Power: return "^";
    case BinaryOp::Union: return "|";
    case BinaryOp::Intersection: return "&";
    case BinaryOp::Product: return "@";
    case BinaryOp::Difference: return "\\";
    case BinaryOp::Less: return "<";
    case BinaryOp::Greater: return ">";
    case BinaryOp::LessEqual: return "<=";
    case BinaryOp::GreaterEqual: return ">=";
    case BinaryOp::Equal: return "=";
    case BinaryOp::NotEqual: return "/=";
    case BinaryOp::And: return "and";
    case BinaryOp::Or: return "or";
    }
    return "?";
}

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

class Dumper {
  public:
    std::string run(const Program& program) {
        for (const Object& object : program.objects) {
            line(0, "object " + object.name + " (x[" + std::to_string(object.x_length) +
                        "], a[" + std::to_string(object.a_length) + "]" +
                        (object.has_s ? ", s[" + std::to_string(object.s_length) + "]" : "") +
                        ")");
            for (const ArrayDecl& array : object.arrays) {
                line(1, "array " + array.name + "[" + std::to_string(array.length) + "]");
            }
            statements(1, object.body);
        }
        return out_;
    }

  private:
    void line(int depth, const std::string& text) {
        out_.append(static_cast<std::size_t>(depth) * 2, ' ');
        out_ += text;
        out_ += '\n';
    }

    void statements(int depth, const std::vector<StmtPtr>& body) {
        for (const StmtPtr& stmt : body) {
            statement(depth, *stmt);
        }
    }

    void statement(int depth, const Stmt& stmt) {
        switch (stmt.kind) {
        case StmtKind::Assign:
            line(depth, "assign " + stmt.name);
            expression(depth + 1, *stmt.value);
            break;
        case StmtKind::AssignElement:
            line(depth, "assign-element " + stmt.name);
            expression(depth + 1, *stmt.index);
            expression(depth + 1, *stmt.value);
            break;
        case StmtKind::AssignList: {
            std::string items;
            for (double value : stmt.list) {
                items += (items.empty() ? "" : ", ") + number_text(value);
            }
            line(depth, "assign-list " + stmt.name + " [" + items + "]");
            break;
        }
        case StmtKind::If:
            line(depth, "if");
            expression(depth + 1, *stmt.value);
            line(depth, "then");
            statements(depth + 1, stmt.body);
            if (stmt.has_else) {
                line(depth, "else");
                statements(depth + 1, stmt.orelse);
            }
            line(depth, "endif");
            break;
        case StmtKind::While:
            line(depth, "while");
            expression(depth + 1, *stmt.value);
            line(depth, "loop");
            statements(depth + 1, stmt.body);
            line(depth, "endloop");
            break;
        }
    }

    // The recursion goes as deep as the tree; the line text is made out of line so that each
    // level's stack frame stays small (sanitizer builds multiply frame sizes).
    void expression(int depth, const Expr& expr) {
        node_line(depth, expr);
        for (const ExprPtr& operand : expr.operands) {
            expression(depth + 1, *operand);
        }
    }

    [[gnu::noinline]] void node_line(int depth, const Expr& expr) {
        switch (expr.kind) {
        case ExprKind::Number:
            line(depth, "number " + number_text(expr.number));
            return;
        case ExprKind::Name:
            line(depth, "name " + expr.name);
            return;
        case ExprKind::String:
            line(depth, "string \"" + expr.name + "\"");
            return;
        case ExprKind::Element:
            line(depth, "element " + expr.name);
            return;
        case ExprKind::Call:
            line(depth, "call " + expr.name);
            return;
        case ExprKind::Unary:
            line(depth, "unary " + std::string(unary_name(expr.unary_op)));
            return;
        case ExprKind::Binary:
            line(depth, "binary " + std::string(binary_name(expr.binary_op)));
            return;
        }
    }

    std::string out_;
};

} // namespace

std::string dump_ast(const Program& program) { return Dumper().run(program); }

} // namespace hf
