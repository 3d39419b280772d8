// hf2glsl: HyperFun model -> GLSL, plus the front end's debug dumps and a CPU evaluator.

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "hf2glsl/ast.hpp"
#include "hf2glsl/atomic_write.hpp"
#include "hf2glsl/cli/docs_option.hpp"
#include "hf2glsl/cli/version.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/lexer.hpp"
#include "hf2glsl/parser.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/tape.hpp"

namespace {

struct ToolOptions {
    std::string model;
    std::string output;
    std::string object;
    std::string params;
    bool dump_tokens = false;
    bool dump_ast = false;
    bool dump_tape = false;
    bool eval = false;
    bool grad = false;
    bool interval = false;
    bool no_validate = false;
};

std::string format_number(double value) {
    if (value != value) {
        return "error";
    }
    char text[40];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

// Reads "x y z" lines from stdin and prints f (and the gradient, then s) for each; with `boxes`,
// reads "x0 y0 z0 x1 y1 z1" lines and prints the interval "lo hi" of f over each box.
int evaluate_points(const hf::CompileResult& result, const std::vector<double>& params,
                    bool with_gradient, bool boxes) {
    hf::Evaluator evaluator(result.program, params);
    std::string line;
    int line_number = 0;
    while (std::getline(std::cin, line)) {
        ++line_number;
        if (line.find_first_not_of(" \t\r") == std::string::npos) {
            continue;
        }
        std::istringstream fields(line);
        glm::dvec3 p;
        glm::dvec3 q;
        std::string extra;
        if (boxes) {
            if (!(fields >> p.x >> p.y >> p.z >> q.x >> q.y >> q.z) || (fields >> extra) ||
                !(p.x <= q.x && p.y <= q.y && p.z <= q.z)) {
                std::cerr << "hf2glsl: stdin line " << line_number
                          << ": expected six numbers 'x0 y0 z0 x1 y1 z1' with x0 <= x1, "
                             "y0 <= y1, z0 <= z1\n";
                return 2;
            }
            const hf::Interval bounds = evaluator.interval(p, q);
            std::cout << format_number(bounds.lo) << " " << format_number(bounds.hi) << "\n";
            continue;
        }
        if (!(fields >> p.x >> p.y >> p.z) || (fields >> extra)) {
            std::cerr << "hf2glsl: stdin line " << line_number
                      << ": expected three numbers 'x y z'\n";
            return 2;
        }
        std::string out = format_number(evaluator.value(p));
        // s goes last, so that f and the gradient keep their columns whether or not the object
        // has an s; it is read before gradient() evaluates again.
        std::string attributes;
        for (const double v : evaluator.attributes()) {
            attributes += " " + format_number(v);
        }
        if (with_gradient) {
            const glm::dvec3 g = evaluator.gradient(p);
            out += " " + format_number(g.x) + " " + format_number(g.y) + " " + format_number(g.z);
        }
        std::cout << out << attributes << "\n";
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"hf2glsl: compiles a HyperFun model into a GLSL 4.50 function "
                 "'float hf_model(vec3 p)' (f >= 0 inside), or evaluates it on the CPU."};
    ToolOptions opts;
    app.add_option("model", opts.model, "HyperFun model file (.hf)")->required();
    app.add_option("-o,--output", opts.output,
                   "Write the GLSL to this file (atomically) instead of standard output");
    app.add_option("--object", opts.object,
                   "Object to compile (default: 'my_model', else the first object of the file)");
    app.add_option("-a,--params", opts.params,
                   "Parameters a[1],a[2],... as 'p1,p2,...' (as the HyperFun polygonizer's -a); "
                   "default: the model's '-- params:' comment, else all 0");
    app.add_flag("--dump-tokens", opts.dump_tokens, "Print the tokens, one per line, and stop");
    app.add_flag("--dump-ast", opts.dump_ast, "Print the syntax tree and stop");
    app.add_flag("--dump-tape", opts.dump_tape,
                 "Print the model's tape (docs/tape.md) at the parameters, one instruction a "
                 "line, and stop; exit status 1 with the reason when it has none");
    app.add_flag("--eval", opts.eval,
                 "Read points 'x y z' from standard input, one per line, and print f at each "
                 "with %.9g ('error' where the evaluation fails); an object with an s parameter "
                 "also gets s[1] s[2] ... at the end of the line (its attributes, "
                 "docs/semantics-attributes.md)");
    app.add_flag("--grad", opts.grad,
                 "With --eval: also print the gradient (central differences, h = 1e-5)");
    app.add_flag("--interval", opts.interval,
                 "Read boxes 'x0 y0 z0 x1 y1 z1' from standard input, one per line, and print "
                 "the interval 'lo hi' of f over each (docs/interval.md; -inf inf: unknown)");
    app.add_flag("--no-validate", opts.no_validate, "Skip the glslang check of the generated GLSL");
    app.footer("Exit status: 0 on success, 1 when the model has errors (printed as "
               "file:line:col: error: ...), 2 for bad options or input.");
    app.set_version_flag("--version", hf::cli::version_line("hf2glsl"),
                         "Print the version and the git commit it was built from, and exit");
    hf::cli::add_docs_option(app, "hf2glsl");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }

    std::string error;
    const auto source = hf::read_source_file(opts.model, error);
    if (!source) {
        std::cerr << "hf2glsl: " << error << "\n";
        return 2;
    }
    if (opts.dump_tokens || opts.dump_ast) {
        hf::DiagnosticSink sink;
        const auto tokens = hf::lex(source->text, sink);
        if (opts.dump_tokens) {
            std::cout << hf::dump_tokens(source->text, tokens);
        } else {
            const hf::Program program = hf::parse(tokens, sink);
            std::cout << hf::dump_ast(program);
        }
        std::cerr << hf::format_diagnostics(*source, sink.diagnostics());
        return sink.has_errors() ? 1 : 0;
    }

    hf::CompileOptions compile_options;
    compile_options.object = opts.object;
    compile_options.emit_glsl = !opts.eval && !opts.interval && !opts.dump_tape;
    compile_options.validate_glsl = !opts.no_validate;
    const hf::CompileResult result = hf::compile(*source, compile_options);
    std::cerr << hf::format_diagnostics(*source, result.diagnostics);
    if (!result.ok) {
        return 1;
    }

    std::vector<double> params = result.info.params.value_or(std::vector<double>{});
    if (!opts.params.empty()) {
        const auto parsed = hf::parse_number_list(opts.params, error);
        if (!parsed) {
            std::cerr << "hf2glsl: bad -a value: " << error << "\n";
            return 2;
        }
        params = *parsed;
    }
    if (opts.grad && !opts.eval) {
        std::cerr << "hf2glsl: --grad needs --eval\n";
        return 2;
    }
    if (opts.dump_tape) {
        const hf::tape::LowerResult lowered = hf::tape::lower(*result.program, params);
        if (!lowered.tape) {
            std::cerr << "hf2glsl: " << opts.model << " has no tape: " << lowered.reason << "\n";
            return 1;
        }
        std::cout << hf::tape::dump(*lowered.tape);
        return 0;
    }
    if (opts.eval || opts.interval) {
        return evaluate_points(result, params, opts.grad && opts.eval, opts.interval);
    }
    if (opts.output.empty()) {
        std::cout << result.glsl;
        return 0;
    }
    if (!hf::write_file_atomically(opts.output, result.glsl, error)) {
        std::cerr << "hf2glsl: " << error << "\n";
        return 2;
    }
    return 0;
}
