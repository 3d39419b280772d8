#include "hf2glsl/parser.hpp"

#include <algorithm>
#include <cmath>

#include "hf2glsl/runtime.hpp"

namespace hf {

bool is_condition_operator(BinaryOp op) {
    switch (op) {
    case BinaryOp::Less:
    case BinaryOp::Greater:
    case BinaryOp::LessEqual:
    case BinaryOp::GreaterEqual:
    case BinaryOp::Equal:
    case BinaryOp::NotEqual:
    case BinaryOp::And:
    case BinaryOp::Or:
        return true;
    default:
        return false;
    }
}

namespace {

// Thrown after an error has been reported, to unwind to the nearest recovery point.
struct ParseError {};

// Thrown after "nesting is too deep": parsing stops, since recovering inside hundreds of open
// blocks would report each of them as unclosed.
struct NestingTooDeep {};

bool is_relational(TokenKind kind) {
    return kind == TokenKind::Less || kind == TokenKind::Greater || kind == TokenKind::LessEqual ||
           kind == TokenKind::GreaterEqual || kind == TokenKind::Equal ||
           kind == TokenKind::NotEqual;
}

BinaryOp relational_op(TokenKind kind) {
    switch (kind) {
    case TokenKind::Less: return BinaryOp::Less;
    case TokenKind::Greater: return BinaryOp::Greater;
    case TokenKind::LessEqual: return BinaryOp::LessEqual;
    case TokenKind::GreaterEqual: return BinaryOp::GreaterEqual;
    case TokenKind::Equal: return BinaryOp::Equal;
    default: return BinaryOp::NotEqual;
    }
}

bool is_header_array(const std::string& name) { return name == "x" || name == "a" || name == "s"; }

class Parser {
  public:
    Parser(const std::vector<Token>& tokens, DiagnosticSink& sink)
        : tokens_(tokens), sink_(sink) {}

    // program := object { object }
    Program program() {
        Program result;
        if (peek().kind == TokenKind::End) {
            sink_.error(peek().offset, "the file defines no object: expected 'name(x[3], a[1]) "
                                       "{ ... }'");
            return result;
        }
        try {
            while (peek().kind != TokenKind::End) {
                const std::size_t before = pos_;
                result.objects.push_back(object());
                if (pos_ == before) {
                    advance(); // never loop without progress
                }
            }
        } catch (const NestingTooDeep&) {
            // Reported where it was thrown; a file with errors may leave the tree incomplete.
        }
        return result;
    }

  private:
    // ---- token helpers -------------------------------------------------------------------

    const Token& peek(std::size_t ahead = 0) const {
        const std::size_t index = std::min(pos_ + ahead, tokens_.size() - 1);
        return tokens_[index];
    }
    bool at(TokenKind kind) const { return peek().kind == kind; }
    const Token& advance() {
        const Token& token = peek();
        if (pos_ < tokens_.size() - 1) {
            ++pos_;
        }
        return token;
    }
    bool accept(TokenKind kind) {
        if (at(kind)) {
            advance();
            return true;
        }
        return false;
    }

    static std::string describe(const Token& token) {
        switch (token.kind) {
        case TokenKind::Identifier:
        case TokenKind::Number:
            return "'" + token.text + "'";
        case TokenKind::String:
            return "a string";
        default:
            return std::string(token_kind_name(token.kind));
        }
    }

    [[noreturn]] void fail(std::size_t offset, std::string message) {
        sink_.error(offset, std::move(message));
        throw ParseError{};
    }
    [[noreturn]] void fail_expected(std::string_view what) {
        fail(peek().offset, "expected " + std::string(what) + " but found " + describe(peek()));
    }
    const Token& expect(TokenKind kind, std::string_view what = {}) {
        if (!at(kind)) {
            fail_expected(what.empty() ? token_kind_name(kind) : what);
        }
        return advance();
    }

    // A missing keyword that only separates two parts: report it and go on as if it were there.
    void expect_or_assume(TokenKind kind, std::string_view what) {
        if (!accept(kind)) {
            sink_.error(peek().offset, "expected " + std::string(what) + " but found " +
                                           describe(peek()));
        }
    }

    struct DepthGuard {
        Parser& parser;
        DepthGuard(Parser& p, std::size_t offset) : parser(p) {
            if (++parser.depth_ > k_max_nesting) {
                --parser.depth_;
                parser.sink_.error(offset, "nesting is too deep (more than " +
                                               std::to_string(k_max_nesting) + " levels)");
                throw NestingTooDeep{};
            }
        }
        ~DepthGuard() { --parser.depth_; }
    };

    // ---- objects -------------------------------------------------------------------------

    // An array size in a header or declaration: a number, rounded, between 1 and the limit.
    int array_size(const std::string& array_name) {
        const Token& size = expect(TokenKind::Number, "an array size");
        const double rounded = ops::round_half_up(size.number);
        if (rounded < 1) {
            fail(size.offset, "array '" + array_name + "' must have at least 1 element");
        }
        if (rounded > k_max_array_length) {
            fail(size.offset, "array '" + array_name + "' has " + size.text +
                                  " elements; the limit is " +
                                  std::to_string(k_max_array_length));
        }
        return static_cast<int>(rounded);
    }

    // header_array := NAME "[" NUM "]"  where NAME is the expected x, a or s
    int header_array(std::string_view expected) {
        const Token& name = peek();
        if (name.kind != TokenKind::Identifier || name.text != expected) {
            fail_expected("'" + std::string(expected) + "'");
        }
        advance();
        expect(TokenKind::LeftBracket);
        const int length = array_size(std::string(expected));
        expect(TokenKind::RightBracket);
        return length;
    }

    // object := NAME "(" "x" "[" NUM "]" "," "a" "[" NUM "]" [ "," "s" "[" NUM "]" ] ")"
    //           "{" { "array" decl { "," decl } ";" } { stmt } "}"
    Object object() {
        Object result;
        result.offset = peek().offset;
        try {
            const Token& name = peek();
            if (name.kind != TokenKind::Identifier) {
                fail_expected("an object name");
            }
            if (is_header_array(name.text)) {
                fail(name.offset, "'" + name.text + "' is reserved and cannot name an object");
            }
            advance();
            result.name = name.text;
            expect(TokenKind::LeftParen);
            result.x_length = header_array("x");
            expect(TokenKind::Comma);
            result.a_length = header_array("a");
            if (accept(TokenKind::Comma)) {
                result.s_length = header_array("s");
                result.has_s = true;
            }
            expect(TokenKind::RightParen);
        } catch (const ParseError&) {
            // Skip the rest of the header; the body is still parsed for its own errors.
            while (!at(TokenKind::LeftBrace) && !at(TokenKind::End)) {
                advance();
            }
        }
        const std::size_t open_brace = peek().offset;
        if (!accept(TokenKind::LeftBrace)) {
            if (!at(TokenKind::End)) {
                sink_.error(peek().offset,
                            "expected '{' but found " + describe(peek()));
            }
            return result;
        }
        body(result, open_brace);
        return result;
    }

    void body(Object& object, std::size_t open_brace) {
        bool seen_statement = false;
        while (!at(TokenKind::RightBrace) && !at(TokenKind::End)) {
            if (at(TokenKind::KwArray)) {
                if (seen_statement) {
                    sink_.error(peek().offset,
                                "array declarations must come before the first statement");
                }
                guarded_statement([&] { declarations(object); });
                continue;
            }
            seen_statement = true;
            guarded_statement([&] { object.body.push_back(statement()); });
        }
        object.end_offset = peek().offset;
        if (!accept(TokenKind::RightBrace)) {
            sink_.error(peek().offset, "expected '}' to close object '" + object.name +
                                           "' but found end of file");
            sink_.note(open_brace, "the '{' of object '" + object.name + "' is never closed");
        }
    }

    // "array" decl { "," decl } ";"   with   decl := IDENT "[" NUM "]"
    void declarations(Object& object) {
        expect(TokenKind::KwArray);
        do {
            const Token& name = expect(TokenKind::Identifier, "an array name");
            if (is_header_array(name.text)) {
                fail(name.offset, "'" + name.text + "' is reserved and cannot name an array");
            }
            expect(TokenKind::LeftBracket);
            const int length = array_size(name.text);
            expect(TokenKind::RightBracket);
            object.arrays.push_back({name.text, name.offset, length});
        } while (accept(TokenKind::Comma));
        expect(TokenKind::Semicolon);
    }

    // Runs one statement parser; after an error skips to the end of the statement.
    template <typename Parse> void guarded_statement(Parse parse) {
        const std::size_t before = pos_;
        try {
            parse();
        } catch (const ParseError&) {
            synchronize(before);
        }
    }

    void synchronize(std::size_t before) {
        if (pos_ == before && (at(TokenKind::KwEndif) || at(TokenKind::KwElse) ||
                               at(TokenKind::KwEndloop))) {
            // A stray block end: skip it with its ';' so it gives one message.
            advance();
            accept(TokenKind::Semicolon);
            return;
        }
        while (!at(TokenKind::End)) {
            const TokenKind kind = peek().kind;
            if (kind == TokenKind::Semicolon) {
                advance();
                return;
            }
            if (kind == TokenKind::RightBrace || kind == TokenKind::KwEndif ||
                kind == TokenKind::KwElse || kind == TokenKind::KwEndloop) {
                if (pos_ == before) {
                    advance();
                }
                return;
            }
            advance();
        }
    }

    // ---- statements ----------------------------------------------------------------------

    // stmt := IDENT "=" expr ";" | ARRAY "[" expr "]" "=" expr ";"
    //       | ARRAY "=" "[" lit { "," lit } "]" ";"
    //       | "if" cond "then" { stmt } [ "else" { stmt } ] "endif" ";"
    //       | "while" cond "loop" { stmt } "endloop" ";"
    StmtPtr statement() {
        DepthGuard guard(*this, peek().offset);
        switch (peek().kind) {
        case TokenKind::KwIf:
            return if_statement();
        case TokenKind::KwWhile:
            return while_statement();
        case TokenKind::Identifier:
            return assignment();
        default:
            fail_expected("a statement ('name = ...;', 'if' or 'while')");
        }
    }

    StmtPtr assignment() {
        auto stmt = std::make_unique<Stmt>();
        const Token& name = advance();
        stmt->offset = name.offset;
        stmt->name = name.text;
        if (name.text == "endwhile" && at(TokenKind::Semicolon)) {
            fail(name.offset, "HyperFun has no 'endwhile': a loop ends with 'endloop;'");
        }
        if (accept(TokenKind::LeftBracket)) {
            stmt->kind = StmtKind::AssignElement;
            stmt->index = expression_only();
            expect(TokenKind::RightBracket);
            expect(TokenKind::Equal, "'='");
            stmt->value = expression_only();
        } else {
            expect(TokenKind::Equal, "'=' or '['");
            if (at(TokenKind::LeftBracket)) {
                stmt->kind = StmtKind::AssignList;
                literal_list(*stmt);
            } else {
                stmt->kind = StmtKind::Assign;
                stmt->value = expression_only();
            }
        }
        expect(TokenKind::Semicolon, "';'");
        return stmt;
    }

    // "[" lit { "," lit } "]"   with   lit := [ "+" | "-" ] NUM
    void literal_list(Stmt& stmt) {
        expect(TokenKind::LeftBracket);
        do {
            double sign = 1.0;
            if (accept(TokenKind::Minus)) {
                sign = -1.0;
            } else {
                accept(TokenKind::Plus);
            }
            if (!at(TokenKind::Number)) {
                fail(peek().offset, "array lists hold only numbers: expected a number but found " +
                                        describe(peek()));
            }
            stmt.list.push_back(sign * advance().number);
        } while (accept(TokenKind::Comma));
        expect(TokenKind::RightBracket, "',' or ']'");
    }

    StmtPtr if_statement() {
        auto stmt = std::make_unique<Stmt>();
        stmt->kind = StmtKind::If;
        stmt->offset = advance().offset;
        stmt->value = condition();
        expect_or_assume(TokenKind::KwThen, "'then'");
        block(stmt->body, {TokenKind::KwElse, TokenKind::KwEndif});
        if (accept(TokenKind::KwElse)) {
            stmt->has_else = true;
            block(stmt->orelse, {TokenKind::KwEndif});
        }
        expect(TokenKind::KwEndif, "'else' or 'endif'");
        expect(TokenKind::Semicolon, "';' after 'endif'");
        return stmt;
    }

    StmtPtr while_statement() {
        auto stmt = std::make_unique<Stmt>();
        stmt->kind = StmtKind::While;
        stmt->offset = advance().offset;
        stmt->value = condition();
        expect_or_assume(TokenKind::KwLoop, "'loop'");
        block(stmt->body, {TokenKind::KwEndloop});
        expect(TokenKind::KwEndloop, "'endloop'");
        expect(TokenKind::Semicolon, "';' after 'endloop'");
        return stmt;
    }

    void block(std::vector<StmtPtr>& into, std::initializer_list<TokenKind> terminators) {
        auto ends = [&] {
            for (TokenKind kind : terminators) {
                if (at(kind)) {
                    return true;
                }
            }
            return at(TokenKind::RightBrace) || at(TokenKind::End);
        };
        while (!ends()) {
            if (at(TokenKind::KwArray)) {
                fail(peek().offset, "array declarations must come before the first statement");
            }
            guarded_statement([&] { into.push_back(statement()); });
        }
    }

    // ---- conditions ----------------------------------------------------------------------

    // cond := cmp { ("and" | "or") cmp }
    ExprPtr condition() {
        ExprPtr left = comparison();
        while (at(TokenKind::KwAnd) || at(TokenKind::KwOr)) {
            const Token& op = advance();
            left = binary(op.kind == TokenKind::KwAnd ? BinaryOp::And : BinaryOp::Or, op.offset,
                          std::move(left), comparison());
        }
        if (at(TokenKind::KwXor)) {
            fail(peek().offset, "'xor' is reserved but not an operator: write "
                                "'(a or b) and not (a and b)'");
        }
        return left;
    }

    // cmp := bprim { ("<" | ">" | "<=" | ">=" | "=" | "/=") bprim }
    ExprPtr comparison() {
        ExprPtr left = negation();
        while (is_relational(peek().kind)) {
            const Token& op = advance();
            left = binary(relational_op(op.kind), op.offset, std::move(left), negation());
        }
        return left;
    }

    // bprim := "not" bprim | expr      (a parenthesised condition is an expr's primary here)
    ExprPtr negation() {
        if (at(TokenKind::KwNot)) {
            DepthGuard guard(*this, peek().offset);
            auto expr = std::make_unique<Expr>();
            expr->kind = ExprKind::Unary;
            expr->unary_op = UnaryOp::Not;
            expr->offset = advance().offset;
            expr->operands.push_back(negation());
            return measured(std::move(expr));
        }
        return expression(true);
    }

    // ---- expressions ---------------------------------------------------------------------

    // An expression outside a condition: comparisons and logic operators are not allowed.
    ExprPtr expression_only() {
        ExprPtr expr = expression(false);
        const TokenKind next = peek().kind;
        if (is_relational(next) || next == TokenKind::KwAnd || next == TokenKind::KwOr ||
            next == TokenKind::KwNot) {
            fail(peek().offset, "comparison and logic operators are allowed only in 'if' and "
                                "'while' conditions");
        }
        return expr;
    }

    ExprPtr binary(BinaryOp op, std::size_t offset, ExprPtr left, ExprPtr right) {
        auto expr = std::make_unique<Expr>();
        expr->kind = ExprKind::Binary;
        expr->binary_op = op;
        expr->offset = offset;
        expr->operands.push_back(std::move(left));
        expr->operands.push_back(std::move(right));
        return measured(std::move(expr));
    }

    // Sets the node's height from its operands; too tall a tree is an error.
    ExprPtr measured(ExprPtr expr) {
        int tallest = 0;
        for (const ExprPtr& operand : expr->operands) {
            tallest = std::max(tallest, operand->height);
        }
        expr->height = tallest + 1;
        if (expr->height > k_max_expression_height) {
            fail(expr->offset, "expression is too long or too deeply nested (more than " +
                                   std::to_string(k_max_expression_height) +
                                   " operators in a chain)");
        }
        return expr;
    }

    // expr := term1 { ("+" | "-" | "|" | "&" | "\" | "@") term1 }
    ExprPtr expression(bool in_condition) {
        ExprPtr left = product(in_condition);
        for (;;) {
            BinaryOp op;
            switch (peek().kind) {
            case TokenKind::Plus: op = BinaryOp::Add; break;
            case TokenKind::Minus: op = BinaryOp::Subtract; break;
            case TokenKind::Pipe: op = BinaryOp::Union; break;
            case TokenKind::Ampersand: op = BinaryOp::Intersection; break;
            case TokenKind::Backslash: op = BinaryOp::Difference; break;
            case TokenKind::At: op = BinaryOp::Product; break;
            default: return left;
            }
            const std::size_t offset = advance().offset;
            left = binary(op, offset, std::move(left), product(in_condition));
        }
    }

    // term1 := term2 { ("*" | "/") term2 }
    ExprPtr product(bool in_condition) {
        ExprPtr left = power(in_condition);
        while (at(TokenKind::Star) || at(TokenKind::Slash)) {
            const Token& op = advance();
            left = binary(op.kind == TokenKind::Star ? BinaryOp::Multiply : BinaryOp::Divide,
                          op.offset, std::move(left), power(in_condition));
        }
        return left;
    }

    // term2 := unary { "^" unary }          (left-associative: a^b^c = (a^b)^c)
    ExprPtr power(bool in_condition) {
        ExprPtr left = unary(in_condition);
        while (at(TokenKind::Caret)) {
            const std::size_t offset = advance().offset;
            left = binary(BinaryOp::Power, offset, std::move(left), unary(in_condition));
        }
        return left;
    }

    // unary := ("+" | "-" | "~") unary | primary      (binds tighter than ^: -x^2 = (-x)^2)
    ExprPtr unary(bool in_condition) {
        UnaryOp op;
        switch (peek().kind) {
        case TokenKind::Plus: op = UnaryOp::Plus; break;
        case TokenKind::Minus: op = UnaryOp::Minus; break;
        case TokenKind::Tilde: op = UnaryOp::Negate; break;
        default: return primary(in_condition);
        }
        DepthGuard guard(*this, peek().offset);
        auto expr = std::make_unique<Expr>();
        expr->kind = ExprKind::Unary;
        expr->unary_op = op;
        expr->offset = advance().offset;
        expr->operands.push_back(unary(in_condition));
        return measured(std::move(expr));
    }

    // primary := NUM | "(" expr ")" | NAME | NAME "[" expr "]" | NAME "(" args ")"
    //            (inside a condition the parentheses may hold a whole condition)
    ExprPtr primary(bool in_condition) {
        const Token& token = peek();
        auto expr = std::make_unique<Expr>();
        expr->offset = token.offset;
        switch (token.kind) {
        case TokenKind::Number:
            advance();
            expr->kind = ExprKind::Number;
            expr->number = token.number;
            return expr;
        case TokenKind::LeftParen: {
            DepthGuard guard(*this, token.offset);
            advance();
            ExprPtr inner = in_condition ? condition() : expression_only();
            expect(TokenKind::RightParen, "')'");
            return inner;
        }
        case TokenKind::Identifier:
            advance();
            expr->name = token.text;
            if (at(TokenKind::LeftBracket)) {
                DepthGuard guard(*this, peek().offset);
                advance();
                expr->kind = ExprKind::Element;
                expr->operands.push_back(expression_only());
                expect(TokenKind::RightBracket, "']'");
            } else if (accept(TokenKind::LeftParen)) {
                expr->kind = ExprKind::Call;
                arguments(*expr);
            } else {
                expr->kind = ExprKind::Name;
            }
            return measured(std::move(expr));
        case TokenKind::String:
            fail(token.offset, "a string can only be a function argument");
        case TokenKind::KwNot:
            fail(token.offset,
                 "'not' is allowed only in 'if' and 'while' conditions");
        default:
            fail_expected("an expression");
        }
    }

    // args := [ arg { "," arg } ]   with   arg := expr | STRING
    void arguments(Expr& call) {
        DepthGuard guard(*this, call.offset);
        if (accept(TokenKind::RightParen)) {
            return;
        }
        do {
            if (at(TokenKind::String)) {
                auto text = std::make_unique<Expr>();
                text->kind = ExprKind::String;
                text->offset = peek().offset;
                text->name = advance().text;
                call.operands.push_back(std::move(text));
            } else {
                call.operands.push_back(expression_only());
            }
        } while (accept(TokenKind::Comma));
        expect(TokenKind::RightParen, "',' or ')'");
    }

    const std::vector<Token>& tokens_;
    DiagnosticSink& sink_;
    std::size_t pos_ = 0;
    int depth_ = 0;
};

} // namespace

Program parse(const std::vector<Token>& tokens, DiagnosticSink& sink) {
    return Parser(tokens, sink).program();
}

} // namespace hf
