#pragma once
// Helpers shared by the front-end tests.

#include <string>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"

namespace hf::test {

/// Compiles `text` (named "test.hf") without GLSL validation unless asked.
inline CompileResult compile_text(const std::string& text, bool with_glsl = false,
                                  const std::string& object = "") {
    CompileOptions options;
    options.object = object;
    options.emit_glsl = with_glsl;
    options.validate_glsl = with_glsl;
    return compile(SourceFile{"test.hf", text}, options);
}

/// "line:col: message" of every diagnostic, one per line.
inline std::string diagnostics_text(const CompileResult& result, const std::string& text) {
    std::string out;
    for (const Diagnostic& d : result.diagnostics) {
        const LineColumn where = line_column(text, d.offset);
        out += std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + d.message +
               "\n";
    }
    return out;
}

/// f at p of a one-object program whose body is `body` (the result assigned as `my_model`).
inline double eval_body(const std::string& body, glm::dvec3 p = glm::dvec3(0.0)) {
    const std::string text = "my_model(x[3], a[1]) {\n" + body + "\n}\n";
    const CompileResult result = compile_text(text);
    if (!result.ok) {
        throw std::runtime_error("does not compile:\n" + diagnostics_text(result, text));
    }
    Evaluator evaluator(result.program, {});
    return evaluator.value(p);
}

} // namespace hf::test
