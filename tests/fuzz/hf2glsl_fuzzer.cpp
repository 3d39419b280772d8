// libFuzzer target for the front end: the input bytes are a model file, run through lexing,
// parsing, checking, GLSL emission with glslang validation (CompileOptions defaults) and, when
// the model compiles, CPU evaluation at a few fixed points. Besides the sanitizers' findings it
// aborts when an invariant of compile() does not hold:
//   - a failed compilation has at least one error and no program or GLSL; a successful one has
//     both and no error;
//   - every diagnostic points inside the text (its offset is at most the text's length);
//   - no "internal error" (the generated GLSL must always compile);
//   - every line of the GLSL maps to a place inside the text or to none (glsl_line_offsets).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/glsl_emitter.hpp"

namespace {

/// Prints what went wrong and aborts, so that libFuzzer records the input as a crash.
[[noreturn]] void violated(const char* what, const std::string& detail) {
    std::fprintf(stderr, "hf2glsl_fuzzer: %s\n%s\n", what, detail.c_str());
    std::abort();
}

/// Points where the CPU evaluator runs: the origin, inside the default box, far outside it.
/// Few, since every evaluation may run the whole loop budget.
constexpr double k_points[][3] = {{0.0, 0.0, 0.0}, {1.0, -2.0, 0.5}, {1e3, -1e3, 1e-3}};

} // namespace

/// libFuzzer's entry point: one model per call. Always returns 0.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const hf::SourceFile source{"fuzz.hf", std::string(reinterpret_cast<const char*>(data), size)};
    const hf::CompileResult result = hf::compile(source, hf::CompileOptions{});

    bool has_error = false;
    for (const hf::Diagnostic& diagnostic : result.diagnostics) {
        if (diagnostic.offset > source.text.size()) {
            violated("a diagnostic points past the end of the text", diagnostic.message);
        }
        if (diagnostic.message.rfind("internal error", 0) == 0) {
            violated("internal error", diagnostic.message);
        }
        has_error = has_error || diagnostic.severity == hf::Severity::Error;
    }
    // Formatting exercises line_column and the caret line for every offset.
    const std::string formatted = hf::format_diagnostics(source, result.diagnostics);
    if (result.ok == has_error) {
        violated("'ok' does not match the diagnostics", formatted);
    }
    if (!result.ok) {
        if (result.program != nullptr || !result.glsl.empty()) {
            violated("a failed compilation returned a program or GLSL", formatted);
        }
        return 0;
    }
    if (result.program == nullptr || result.glsl.empty()) {
        violated("a successful compilation returned no program or no GLSL", "");
    }
    if (result.glsl_line_offsets.size() !=
        static_cast<std::size_t>(std::count(result.glsl.begin(), result.glsl.end(), '\n'))) {
        violated("glsl_line_offsets does not have one entry per GLSL line", "");
    }
    for (const std::size_t offset : result.glsl_line_offsets) {
        if (offset != hf::k_no_source_offset && offset > source.text.size()) {
            violated("a GLSL line maps past the end of the text", std::to_string(offset));
        }
    }

    hf::Evaluator evaluator(result.program, result.info.params.value_or(std::vector<double>{}));
    for (const auto& point : k_points) {
        evaluator.value(glm::dvec3(point[0], point[1], point[2]));
    }
    evaluator.gradient(glm::dvec3(k_points[1][0], k_points[1][1], k_points[1][2]));
    return 0;
}
