// models/ together must use every library function of docs/hyperfun/LIBRARY.md sections 2
// to 6 and every language construct (issue: "Models").

#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/compile.hpp"
#include "tests/data_files.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

// Everything a set of programs uses, as words ("call:hfsphere", "binary:|", "stmt:while").
class Usage {
  public:
    void program(const Program& program) {
        if (program.objects.size() > 1) {
            used_.insert("several objects");
        }
        for (const Object& object : program.objects) {
            if (!object.arrays.empty()) {
                used_.insert("array declaration");
            }
            if (object.has_s) {
                used_.insert("s header");
            }
            statements(object.body);
        }
    }
    const std::set<std::string>& used() const { return used_; }

  private:
    void statements(const std::vector<StmtPtr>& body) {
        for (const StmtPtr& stmt : body) {
            switch (stmt->kind) {
            case StmtKind::Assign: used_.insert("stmt:assign"); break;
            case StmtKind::AssignElement: used_.insert("stmt:element"); break;
            case StmtKind::AssignList:
                used_.insert("stmt:list");
                for (double v : stmt->list) {
                    if (v < 0) {
                        used_.insert("negative literal in a list");
                    }
                }
                break;
            case StmtKind::If:
                used_.insert(stmt->has_else ? "stmt:if-else" : "stmt:if");
                break;
            case StmtKind::While: used_.insert("stmt:while"); break;
            }
            if (stmt->value) {
                expression(*stmt->value);
            }
            if (stmt->index) {
                expression(*stmt->index);
            }
            statements(stmt->body);
            statements(stmt->orelse);
        }
    }

    void expression(const Expr& expr) {
        static const char* const binary_names[] = {"+", "-", "*", "/", "^", "|", "&", "@", "\\",
                                                   "<", ">", "<=", ">=", "=", "/=", "and", "or"};
        static const char* const unary_names[] = {"+", "-", "~", "not"};
        switch (expr.kind) {
        case ExprKind::Binary:
            used_.insert(std::string("binary:") +
                         binary_names[static_cast<int>(expr.binary_op)]);
            break;
        case ExprKind::Unary:
            used_.insert(std::string("unary:") + unary_names[static_cast<int>(expr.unary_op)]);
            break;
        case ExprKind::Call:
            if (expr.builtin != nullptr) {
                used_.insert("call:" + std::string(expr.builtin->name));
            } else {
                used_.insert("object call with " + std::to_string(expr.operands.size()) +
                             " arrays");
            }
            break;
        default:
            break;
        }
        for (const ExprPtr& operand : expr.operands) {
            expression(*operand);
        }
    }

    std::set<std::string> used_;
};

Usage usage_of_models() {
    Usage usage;
    for (const fs::path& model : test::data_files(HFSKETCH_MODELS_DIR, ".hf")) {
        std::string error;
        const auto source = read_source_file(model.string(), error);
        EXPECT_TRUE(source) << error;
        if (!source) {
            continue;
        }
        CompileOptions options;
        options.emit_glsl = false;
        const CompileResult result = compile(*source, options);
        EXPECT_TRUE(result.ok) << model;
        if (result.ok) {
            usage.program(result.program->program);
        }
    }
    return usage;
}

TEST(ModelCoverage, EveryLibraryFunctionOfSections2To6IsUsed) {
    const Usage usage = usage_of_models();
    for (const Builtin& builtin : builtins()) {
        if (builtin.group == BuiltinGroup::Builtin || builtin.group == BuiltinGroup::Attribute) {
            continue;
        }
        EXPECT_EQ(usage.used().count("call:" + std::string(builtin.name)), 1u)
            << builtin.display_name << " is used by no model in models/";
    }
}

TEST(ModelCoverage, EveryLanguageConstructIsUsed) {
    const Usage usage = usage_of_models();
    for (const char* construct :
         {"several objects", "array declaration", "s header", "stmt:assign", "stmt:element",
          "stmt:list", "negative literal in a list", "stmt:if", "stmt:if-else", "stmt:while",
          "object call with 2 arrays", "object call with 3 arrays", "binary:+", "binary:-",
          "binary:*", "binary:/", "binary:^", "binary:|", "binary:&", "binary:@", "binary:\\",
          "binary:<", "binary:>", "binary:<=", "binary:>=", "binary:=", "binary:/=", "binary:and",
          "binary:or", "unary:+", "unary:-", "unary:~", "unary:not"}) {
        EXPECT_EQ(usage.used().count(construct), 1u) << construct << " is used by no model";
    }
}

} // namespace
} // namespace hf
