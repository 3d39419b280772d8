#include "hf2glsl/compile.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "hf2glsl/checker.hpp"
#include "hf2glsl/glsl_emitter.hpp"
#include "hf2glsl/glsl_sources.hpp"
#include "hf2glsl/glsl_validate.hpp"
#include "hf2glsl/lexer.hpp"
#include "hf2glsl/parser.hpp"
#include "hf2glsl/squares.hpp"

namespace hf {

namespace {

// Largest model file read (a bigger one is refused before it is parsed).
constexpr std::streamoff k_max_source_bytes = 64 << 20;

/// glslang's complaint about the emitted model GLSL `glsl` in a fragment shader that calls it, as
/// the internal error to report; nothing when it compiles.
std::optional<std::string> glsl_complaint(const std::string& glsl) {
    const GlslCheck validation = validate_glsl_fragment(
        "#version 450\n" + glsl +
        "\nout vec4 hf_color;\nvoid main() { hf_color = vec4(hf_model(vec3(0.0)), "
        "hf_model_interval(vec3(-1.0), vec3(1.0)), 0.0); }\n");
    if (validation.ok) {
        return std::nullopt;
    }
    return "internal error: the generated GLSL does not compile (please report this model):\n" +
           validation.log;
}

/// Whether a "-- params:" value is the word "none" (any case).
bool is_none(std::string text) {
    const std::size_t first = text.find_first_not_of(" \t");
    text = first == std::string::npos ? "" : text.substr(first);
    for (char& c : text) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return text == "none";
}

// Reads "-- bbox: ..." and "-- params: ..." comment lines into `info`. A comment never makes a
// program fail (the HyperFun tools ignore comments): one that does not parse is a warning and
// is ignored, and "-- params: none" means no parameters.
void read_metadata_comments(const std::string& text, ModelInfo& info, DiagnosticSink& sink) {
    std::size_t line_start = 0;
    while (line_start < text.size()) {
        std::size_t line_end = text.find('\n', line_start);
        if (line_end == std::string::npos) {
            line_end = text.size();
        }
        const std::string line = text.substr(line_start, line_end - line_start);
        const std::size_t comment = line.find("--");
        if (comment != std::string::npos) {
            std::string rest = line.substr(comment + 2);
            const std::size_t first = rest.find_first_not_of(" \t");
            rest = first == std::string::npos ? "" : rest.substr(first);
            std::string lower = rest;
            for (char& c : lower) {
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            }
            auto value_after = [&](const std::string& key) -> std::optional<std::string> {
                if (lower.rfind(key, 0) != 0) {
                    return std::nullopt;
                }
                std::string value = rest.substr(key.size());
                while (!value.empty() && (value.back() == '\r' || value.back() == ' ')) {
                    value.pop_back();
                }
                return value;
            };
            const std::size_t at = line_start + comment;
            std::string error;
            if (auto value = value_after("bbox:")) {
                if (auto box = parse_bbox(*value, error)) {
                    info.bbox = box;
                } else {
                    sink.warning(at, "'-- bbox:' comment ignored: " + error);
                }
            } else if (auto params = value_after("params:")) {
                if (is_none(*params)) {
                    info.params = std::vector<double>{};
                } else if (auto numbers = parse_number_list(*params, error)) {
                    info.params = numbers;
                } else {
                    const bool empty = params->find_first_not_of(" \t") == std::string::npos;
                    sink.warning(at, "'-- params:' comment ignored: expected 'none' or numbers "
                                     "separated by commas" +
                                         (empty ? std::string() : " (" + error + ")"));
                }
            }
        }
        line_start = line_end + 1;
    }
}

} // namespace

std::optional<SourceFile> read_source_file(const std::string& path, std::string& error) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        error = "cannot open model file '" + path + "': " + std::strerror(errno);
        return std::nullopt;
    }
    file.seekg(0, std::ios::end);
    const std::streamoff size = file.tellg();
    if (size < 0) {
        error = "cannot read model file '" + path + "'";
        return std::nullopt;
    }
    if (size > k_max_source_bytes) {
        error = "model file '" + path + "' is " + std::to_string(size >> 20) +
                " MiB; the limit is " + std::to_string(k_max_source_bytes >> 20) + " MiB";
        return std::nullopt;
    }
    file.seekg(0, std::ios::beg);
    std::string text(static_cast<std::size_t>(size), '\0');
    if (!file.read(text.data(), size)) {
        error = "cannot read model file '" + path + "'";
        return std::nullopt;
    }
    return SourceFile{path, std::move(text)};
}

CompileResult compile(const SourceFile& source, const CompileOptions& options) {
    CompileResult result;
    DiagnosticSink sink;
    auto program = std::make_shared<CheckedProgram>();
    program->source = source;
    const std::vector<Token> tokens = lex(source.text, sink);
    // Past the token limit only the lexer's error is reported: the part before it is incomplete.
    if (lexed_whole_text(source.text, tokens)) {
        program->program = parse(tokens, sink);
        read_metadata_comments(source.text, result.info, sink);
    }
    if (!sink.has_errors()) {
        program->layouts = check(program->program, sink);
        mark_squares(program->program);
    }
    std::optional<int> main;
    if (!sink.has_errors()) {
        main = choose_object(program->program, options.object, sink);
    }
    if (!sink.has_errors() && main) {
        program->main_object = *main;
        const Object& object = program->program.objects[static_cast<std::size_t>(*main)];
        result.info.object = object.name;
        result.info.param_count = object.a_length;
        if (options.emit_glsl) {
            GlslText glsl = emit_glsl(*program);
            result.glsl = std::move(glsl.text);
            result.glsl_line_offsets = std::move(glsl.line_offsets);
            if (options.validate_glsl) {
                if (std::optional<std::string> complaint = glsl_complaint(result.glsl)) {
                    sink.error(0, std::move(*complaint));
                }
            }
        }
    }
    result.diagnostics = sink.diagnostics();
    if (sink.dropped_errors() > 0) {
        result.diagnostics.push_back(
            {Severity::Note, 0, std::to_string(sink.dropped_errors()) + " more errors not shown"});
    }
    result.ok = !sink.has_errors();
    if (result.ok) {
        result.program = std::move(program);
    } else {
        result.glsl.clear();
        result.glsl_line_offsets.clear();
    }
    return result;
}

bool validate_compiled_glsl(CompileResult& result) {
    if (!result.ok) {
        return false;
    }
    std::optional<std::string> complaint = glsl_complaint(result.glsl);
    if (!complaint) {
        return true;
    }
    result.diagnostics.push_back({Severity::Error, 0, std::move(*complaint)});
    result.ok = false;
    result.program.reset();
    result.glsl.clear();
    result.glsl_line_offsets.clear();
    return false;
}

} // namespace hf
