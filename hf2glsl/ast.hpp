#pragma once
// The syntax tree of a HyperFun file. The parser fills the syntax fields; the checker fills the
// fields marked "resolved", which the back ends read.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace hf {

struct Builtin;

enum class UnaryOp { Plus, Minus, Negate /* ~ */, Not };

enum class BinaryOp {
    Add,
    Subtract,
    Multiply,
    Divide,
    Power,
    Union,        ///< |
    Intersection, ///< &
    Product,      ///< @ (same code as & in the reference)
    Difference,   ///< "\"
    Less,
    Greater,
    LessEqual,
    GreaterEqual,
    Equal,
    NotEqual,
    And,
    Or,
};

/// True for the operators allowed only in if/while conditions.
bool is_condition_operator(BinaryOp op);

enum class ExprKind {
    Number,
    Name,    ///< a bare identifier: a scalar, or an array name as a call argument
    Element, ///< name[index]
    Call,    ///< name(args): a built-in or an earlier object
    String,  ///< "text" (only as a call argument)
    Unary,
    Binary,
};

/// What a Name or Element refers to (resolved).
enum class SymbolKind { Unresolved, Scalar, Array };

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
    ExprKind kind = ExprKind::Number;
    std::size_t offset = 0; ///< first character (the operator for Unary/Binary)
    double number = 0.0;
    std::string name; ///< Name, Element, Call: lower-case identifier; String: contents
    UnaryOp unary_op = UnaryOp::Plus;
    BinaryOp binary_op = BinaryOp::Add;
    /// Unary: [operand]; Binary: [left, right]; Element: [index]; Call: the arguments.
    std::vector<ExprPtr> operands;
    /// Longest path to a leaf (a leaf has 1); bounded by the parser so every recursive walk
    /// of the tree stays far from the stack limit.
    int height = 1;

    // resolved
    SymbolKind symbol = SymbolKind::Unresolved;
    int slot = -1;                    ///< scalar or array slot in the object's frame
    const Builtin* builtin = nullptr; ///< Call of a built-in
    int callee = -1;                  ///< Call of an object: its index in Program::objects
    /// Element: the index is a literal; `constant_index` is then its 0-based value.
    bool has_constant_index = false;
    int constant_index = 0;
    /// Scalar or Element read that may see an unassigned value at run time.
    bool needs_init_check = false;
    /// Multiply whose operands are the same expression without side effects (set by
    /// mark_squares): interval back ends evaluate it once and square it.
    bool is_square = false;
};

enum class StmtKind {
    Assign,        ///< name = value
    AssignElement, ///< name[index] = value
    AssignList,    ///< name = [numbers]
    If,
    While,
};

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;

struct Stmt {
    StmtKind kind = StmtKind::Assign;
    std::size_t offset = 0;      ///< first character of the statement
    std::string name;            ///< assignment target, lower-case
    ExprPtr index;               ///< AssignElement
    ExprPtr value;               ///< Assign, AssignElement; If/While: the condition
    std::vector<double> list;    ///< AssignList
    std::vector<StmtPtr> body;   ///< If: then-branch; While: loop body
    std::vector<StmtPtr> orelse; ///< If: else-branch
    bool has_else = false;

    // resolved
    int slot = -1; ///< target scalar or array slot
    bool has_constant_index = false;
    int constant_index = 0;
};

/// `array name[length]` at the start of an object body.
struct ArrayDecl {
    std::string name;
    std::size_t offset = 0;
    int length = 0;
};

/// One object: NAME(x[n], a[m] [, s[k]]) { arrays; statements; NAME = expr; }
struct Object {
    std::string name; ///< lower-case
    std::size_t offset = 0;
    int x_length = 3;
    int a_length = 1;
    int s_length = 1; ///< 1 when the header has no s
    bool has_s = false;
    std::vector<ArrayDecl> arrays;
    /// Every statement, the final result assignment included (the checker verifies it).
    std::vector<StmtPtr> body;
    std::size_t end_offset = 0; ///< the closing brace
};

struct Program {
    std::vector<Object> objects;
};

/// Indented tree, one node per line, for --dump-ast.
std::string dump_ast(const Program& program);

} // namespace hf
