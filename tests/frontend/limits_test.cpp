// The front end's limits: input far past each one gives a clear error (the whole diagnostic
// list is asserted), never a crash, a hang or gigabytes of memory.

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <unistd.h>

#include <gtest/gtest.h>

#include "hf2glsl/checker.hpp"
#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/lexer.hpp"
#include "hf2glsl/parser.hpp"
#include "test_util.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

using test::compile_text;
using test::diagnostics_text;

/// A file in a fresh temporary folder, removed (folder and all) by the destructor.
class TempFile {
  public:
    explicit TempFile(const std::string& name) {
        folder_ = fs::temp_directory_path() /
                  ("hfsketch_limits_" + std::to_string(static_cast<long>(getpid())) + "_" + name);
        fs::create_directories(folder_);
        path_ = folder_ / name;
    }
    ~TempFile() {
        std::error_code ignored;
        fs::remove_all(folder_, ignored);
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    const fs::path& path() const { return path_; }

    /// Writes `text` as the whole file.
    void write(const std::string& text) const {
        std::ofstream out(path_, std::ios::binary);
        out << text;
        ASSERT_TRUE(out.good()) << "cannot write " << path_;
    }

  private:
    fs::path folder_;
    fs::path path_;
};

TEST(Limits, TenThousandOpenParenthesesAreOneError) {
    const std::string text = "m(x[3],a[1]){ m = " + std::string(10000, '(') + "1; }";
    const CompileResult result = compile_text(text, true);
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(diagnostics_text(result, text),
              "1:274: nesting is too deep (more than 256 levels)\n");
}

TEST(Limits, TenThousandNestedIfsAreOneError) {
    std::string text = "m(x[3],a[1]){\n";
    for (int i = 0; i < 10000; ++i) {
        text += "if 1 > 0 then\n";
    }
    text += "m = 1;\n}\n";
    const CompileResult result = compile_text(text, true);
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(diagnostics_text(result, text),
              "258:1: nesting is too deep (more than 256 levels)\n");
}

// The tallest expression allowed goes through every stage: the recursive walks (checker,
// emitter, glslang, evaluator, --dump-ast) stay within the stack, in sanitizer builds too.
TEST(Limits, TallestExpressionCompilesAndEvaluates) {
    std::string chain = "1";
    for (int i = 0; i < k_max_expression_height - 2; ++i) {
        chain += " + 1";
    }
    const std::string text = "m(x[3],a[1]){ m = " + chain + " + x[1]; }";
    const CompileResult result = compile_text(text, true);
    ASSERT_TRUE(result.ok) << diagnostics_text(result, text);
    EXPECT_FALSE(dump_ast(result.program->program).empty());
    Evaluator evaluator(result.program, {});
    EXPECT_DOUBLE_EQ(evaluator.value({0.5, 0.0, 0.0}), k_max_expression_height - 1 + 0.5);
    EXPECT_NEAR(evaluator.gradient({0.5, 0.0, 0.0}).x, 1.0, 1e-6);
}

// A 50 MB model is refused at the token limit, before anything else grows with it.
TEST(Limits, FiftyMegabytesOfStatementsAreRefusedAtTheTokenLimit) {
    const std::string statement = "v = v * 0.5 + x[1];\n"; // 11 tokens
    std::string text = "my_model(x[3], a[1]) {\nv = 0;\n";
    while (text.size() < 50'000'000) {
        text += statement;
    }
    text += "my_model = v;\n}\n";
    const TempFile file("fifty.hf");
    file.write(text);

    std::string error;
    const std::optional<SourceFile> source = read_source_file(file.path().string(), error);
    ASSERT_TRUE(source) << error;
    const CompileResult result = compile(*source, CompileOptions{});
    EXPECT_FALSE(result.ok);
    // 17 tokens on the first two lines, then 11 per line: token 1048577 is the x of line 95326.
    EXPECT_EQ(diagnostics_text(result, source->text),
              "95326:15: the model is too large: more than 1048576 tokens (names, numbers and "
              "symbols)\n");
}

// Comments cost no tokens: a 50 MB file that is mostly comment compiles and evaluates.
TEST(Limits, FiftyMegabytesOfCommentsCompile) {
    std::string text = "-- bbox: 2\nmy_model(x[3], a[1]) {\n";
    const std::string comment = "-- " + std::string(96, 'c') + "\n";
    while (text.size() < 50'000'000) {
        text += comment;
    }
    text += "my_model = 1 - x[1]^2 - x[2]^2 - x[3]^2;\n}\n";
    const TempFile file("comments.hf");
    file.write(text);

    std::string error;
    const std::optional<SourceFile> source = read_source_file(file.path().string(), error);
    ASSERT_TRUE(source) << error;
    const CompileResult result = compile(*source, CompileOptions{});
    ASSERT_TRUE(result.ok) << format_diagnostics(*source, result.diagnostics);
    Evaluator evaluator(result.program, {});
    EXPECT_DOUBLE_EQ(evaluator.value({0.5, 0.0, 0.0}), 0.75);
}

TEST(Limits, SeventyMegabyteFileIsRefusedBeforeReading) {
    const TempFile file("seventy.hf");
    file.write(std::string(70'000'000, ' '));
    std::string error;
    EXPECT_FALSE(read_source_file(file.path().string(), error));
    EXPECT_EQ(error, "model file '" + file.path().string() + "' is 66 MiB; the limit is 64 MiB");
}

// Objects o0 .. o<count-1>, each calling the one before twice.
std::string doubling_chain(int count) {
    std::string text = "o0(x[3], a[1]) { o0 = x[1]; }\n";
    for (int i = 1; i < count; ++i) {
        const std::string name = "o" + std::to_string(i);
        const std::string callee = "o" + std::to_string(i - 1) + "(x, a)";
        text += name + "(x[3], a[1]) { " + name + " = " + callee + " + " + callee + "; }\n";
    }
    return text;
}

// o<k> makes 2^(k+1) - 2 object calls: o11 makes 4094, o12 8190.
TEST(Limits, ObjectCallsWithinTheLimitWork) {
    const std::string text = doubling_chain(12);
    const CompileResult result = compile_text(text, true, "o11");
    ASSERT_TRUE(result.ok) << diagnostics_text(result, text);
    Evaluator evaluator(result.program, {});
    EXPECT_DOUBLE_EQ(evaluator.value({1.5, 0.0, 0.0}), 1.5 * 2048);
}

// Without the limit o30 would take 2^31 calls per point. The objects calling o12 are not
// reported again.
TEST(Limits, ExponentialObjectCallsAreAnError) {
    const std::string text = doubling_chain(31);
    const CompileResult result = compile_text(text, true, "o30");
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(diagnostics_text(result, text),
              "13:1: object 'o12' makes more than 4096 object calls in one evaluation (the calls "
              "of the objects it calls included)\n");
}

// o<k> calls o<k-1>, ..., o0: its object calls nest k + 1 deep.
TEST(Limits, LongCallChainIsAnError) {
    std::string text = "o0(x[3], a[1]) { o0 = x[1]; }\n";
    for (int i = 1; i < 4000; ++i) {
        const std::string name = "o" + std::to_string(i);
        text += name + "(x[3], a[1]) { " + name + " = o" + std::to_string(i - 1) + "(x, a); }\n";
    }
    const CompileResult result = compile_text(text, true, "o3999");
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(diagnostics_text(result, text),
              "257:1: object 'o256' nests object calls more than 256 deep\n");
}

// Objects o0 .. o<count-1>, each calling the one before at the bottom of a chain of `height`
// additions: the evaluator's recursion goes about count * height levels deep.
std::string deep_call_chain(int count, int height) {
    std::string additions;
    for (int i = 0; i < height; ++i) {
        additions += " + 1";
    }
    std::string text = "o0(x[3], a[1]) { o0 = x[1]" + additions + "; }\n";
    for (int i = 1; i < count; ++i) {
        const std::string name = "o" + std::to_string(i);
        text += name + "(x[3], a[1]) { " + name + " = o" + std::to_string(i - 1) + "(x, a)" +
                additions + "; }\n";
    }
    return text;
}

TEST(Limits, DeepCallChainsWithinTheLimitWork) {
    // Many objects; then o1 is 8005 levels deep, close to the limit.
    for (const auto& [count, height] : {std::pair{20, 300}, std::pair{2, 4000}}) {
        const std::string text = deep_call_chain(count, height);
        const CompileResult result =
            compile_text(text, true, "o" + std::to_string(count - 1));
        ASSERT_TRUE(result.ok) << diagnostics_text(result, text);
        Evaluator evaluator(result.program, {});
        EXPECT_DOUBLE_EQ(evaluator.value({0.5, 0.0, 0.0}), 0.5 + count * height);
    }
}

// 100 objects of 4000 levels each would be 400,000 levels of recursion: a stack overflow. o1 is
// 8005 levels deep, o2 12007.
TEST(Limits, DeepCallChainIsAnErrorNotACrash) {
    const std::string text = deep_call_chain(100, 4000);
    const CompileResult result = compile_text(text, true, "o99");
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(diagnostics_text(result, text),
              "3:1: object 'o2' nests too deeply through its object calls (more than 8192 levels "
              "of statements and expressions)\n");
}

} // namespace
} // namespace hf
