// The tape interpreter's cost on the current GL (docs/tape.md, "Interpreter cost"): per
// interpreter variant (dispatch, unroll, register file), the compile time and the time of a
// full-screen evaluation of sphere-union tapes of N instructions, as ns per instruction per
// pixel, against the same tapes as straight-line GLSL (the per-model compile path); and how
// many instructions one invocation runs before llvmpipe's loop limit ends its loops.
//
//   tape_interpreter_bench [pixels_per_side]    (LP_NUM_THREADS=1 for one core's numbers)

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/glsl_sources.hpp"
#include "hf2glsl/tape/gpu_tape.hpp"
#include "hf2glsl/tape/interpreter_glsl.hpp"
#include "host/field_probe.hpp"
#include "host/gl/tape_buffer.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/render/stopwatch.hpp"
#include "tests/gpu/backends.hpp"
#include "tests/tape_builder.hpp"

namespace hf::test {
namespace {

using render::Clock;
using render::milliseconds_since;
using tape::Op;

// Unions of 1, 8 and 60 spheres: 16, 135 and 1019 instructions (16, 144 and 1024 run).
const int k_spheres[] = {1, 8, 60};

// The tape as straight-line GLSL (no guards: the benchmark's tapes have none).
std::string straight_line_glsl(const tape::Tape& t) {
    std::ostringstream out;
    out << glsl_source("library/core.glsl") << glsl_source("library/math.glsl")
        << "float hf_model(vec3 p) {\n    hf_failed = false;\n";
    for (std::size_t i = 0; i < t.instructions.size(); ++i) {
        const tape::Instruction& in = t.instructions[i];
        const std::string a = "r" + std::to_string(in.a);
        const std::string b = "r" + std::to_string(in.b);
        out << "    float r" << i << " = ";
        switch (in.op) {
        case Op::Constant:
            out << "uintBitsToFloat("
                << std::bit_cast<std::uint32_t>(static_cast<float>(in.constant)) << "u)";
            break;
        case Op::X:
            out << "p.x";
            break;
        case Op::Y:
            out << "p.y";
            break;
        case Op::Z:
            out << "p.z";
            break;
        case Op::Square:
            out << a << " * " << a;
            break;
        case Op::Add:
            out << a << " + " << b;
            break;
        case Op::Sub:
            out << a << " - " << b;
            break;
        case Op::Union:
            out << "hf_set_union(" << a << ", " << b << ")";
            break;
        default:
            std::fprintf(stderr, "straight_line_glsl: no %s\n", tape::op_name(in.op));
            std::exit(1);
        }
        out << ";\n";
    }
    out << "    return hf_failed ? hf_nan() : r" << t.field << ";\n}\n";
    return out.str();
}

std::vector<glm::vec3> screen(int side) {
    std::vector<glm::vec3> points;
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            points.emplace_back(2.0f * i / side - 1.0f, 2.0f * j / side - 1.0f, 0.1f);
        }
    }
    return points;
}

// The least of three timed evaluations (after one untimed), in milliseconds: hf_model at the
// points, or with `boxes` hf_model_interval over boxes of side 0.01 at them.
double evaluate_ms(const host::FieldProbe& probe, const std::vector<glm::vec3>& points,
                   bool boxes) {
    std::vector<glm::vec3> hi;
    for (const glm::vec3& p : points) {
        hi.push_back(p + glm::vec3(0.01f));
    }
    std::string error;
    double best = 1e30;
    for (int run = 0; run < 4; ++run) {
        const Clock::time_point start = Clock::now();
        const bool ok = boxes ? probe.evaluate_boxes(points, hi, {}, error).has_value()
                              : probe.evaluate(points, {}, error).has_value();
        if (!ok) {
            std::fprintf(stderr, "evaluate: %s\n", error.c_str());
            std::exit(1);
        }
        if (run > 0) {
            best = std::min(best, milliseconds_since(start));
        }
    }
    return best;
}

host::GlBuffer bind(const host::GlFunctions& gl, const tape::Tape& t, int registers) {
    std::string error;
    const std::optional<tape::GpuTape> words = tape::encode_for_gpu(t, error, registers);
    if (!words) {
        std::fprintf(stderr, "encode: %s\n", error.c_str());
        std::exit(1);
    }
    host::GlBuffer buffer = host::create_tape_buffer(gl, words->words);
    host::bind_tape_buffer(gl, buffer);
    return buffer;
}

// The probe (with `boxes` the interval probe) for `glsl`, with its compile time (create and a
// first draw, where llvmpipe compiles) in `ms`.
host::FieldProbe compile(const host::GlFunctions& gl, const std::string& glsl, double& ms,
                         bool boxes = false) {
    std::string error;
    const Clock::time_point start = Clock::now();
    std::optional<host::FieldProbe> probe = boxes
                                                ? host::FieldProbe::create_interval(gl, glsl, error)
                                                : host::FieldProbe::create(gl, glsl, error);
    const std::vector<glm::vec3> origin = {glm::vec3(0.0f)};
    if (!probe || !(boxes ? probe->evaluate_boxes(origin, origin, {}, error).has_value()
                          : probe->evaluate(origin, {}, error).has_value())) {
        std::fprintf(stderr, "compile: %s\n", error.c_str());
        std::exit(1);
    }
    ms = milliseconds_since(start);
    return std::move(*probe);
}

// The frames of models/sphere.hf through its GLSL and through its tape (hfSphere lowered):
// the renderer's create time (compiles) and the least total of the passes' times of 3 frames.
void frames(const host::GlFunctions& gl, int size) {
    std::string error;
    std::optional<SourceFile> source =
        read_source_file(std::string(HFSKETCH_MODELS_DIR) + "/sphere.hf", error);
    if (!source) {
        std::fprintf(stderr, "%s\n", error.c_str());
        std::exit(1);
    }
    const CompileResult model = compile(*source, CompileOptions{});
    TapeBuilder b;
    const tape::Tape sphere = b.finish(b.sphere(0.0, 0.0, 0.0, 5.0));
    for (const bool taped : {false, true}) {
        const Clock::time_point start = Clock::now();
        std::optional<render::GpuRenderer> renderer =
            taped ? render::GpuRenderer::create_from_tape(gl, model, sphere, error)
                  : render::GpuRenderer::create(gl, model, error);
        if (!renderer) {
            std::fprintf(stderr, "%s\n", error.c_str());
            std::exit(1);
        }
        const double create_ms = milliseconds_since(start);
        for (const render::Style style : {render::Style::Shaded, render::Style::Strokes}) {
            render::RenderOptions options;
            options.style = style;
            options.width = size;
            options.height = size;
            if (model.info.bbox) {
                options.bbox = *model.info.bbox;
            }
            double best = 1e30;
            std::string passes;
            for (int run = 0; run < 4; ++run) {
                const std::optional<render::RenderResult> result = renderer->render(options, error);
                if (!result) {
                    std::fprintf(stderr, "%s\n", error.c_str());
                    std::exit(1);
                }
                double total = 0.0;
                std::string names;
                for (const auto& [name, ms] : result->stats.pass_ms) {
                    total += ms;
                    char part[64];
                    std::snprintf(part, sizeof part, " %s %.1f", name.c_str(), ms);
                    names += part;
                }
                if (run > 0 && total < best) {
                    best = total;
                    passes = names;
                }
            }
            std::printf("sphere.hf %s, %s %dx%d: create %.0f ms, frame %.1f ms (%s)\n",
                        taped ? "tape" : "GLSL", render::style_name(style), size, size, create_ms,
                        best, passes.c_str() + 1);
        }
    }
}

int run(int side) {
    std::string error;
    const std::unique_ptr<host::GlContext> context = create_context(Backend::Egl, error);
    if (!context) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    const host::GlFunctions& gl = context->gl();
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("%s, %d x %d pixels, LP_NUM_THREADS=%s\n", context->describe().c_str(), side, side,
                threads ? threads : "(unset)");
    const std::vector<glm::vec3> points = screen(side);
    const double pixels = static_cast<double>(points.size());
    std::vector<tape::Tape> tapes;
    std::vector<double> sizes;
    for (const int spheres : k_spheres) {
        tapes.push_back(sphere_union(spheres));
        sizes.push_back(static_cast<double>((tapes.back().instructions.size() + 15) / 16 * 16));
    }

    std::printf("%-40s %10s %9s %9s %9s %12s\n", "variant", "compile ms", "N=16 ms", "N=144 ms",
                "N=1024 ms", "ns/op/pixel");
    struct Variant {
        bool boxes;
        tape::Dispatch dispatch;
        int unroll;
        int registers;
        std::uint32_t op_groups;
    };
    const tape::Dispatch sw = tape::Dispatch::Switch;
    const std::vector<Variant> variants = {
        {false, sw, 1, 64, tape::k_all_ops},
        {false, sw, 8, 64, tape::k_all_ops},
        {false, tape::Dispatch::IfChain, 8, 64, tape::k_all_ops},
        {false, sw, 16, 64, tape::k_all_ops},
        {false, sw, 8, 16, tape::k_all_ops},
        {false, sw, 8, 128, tape::k_all_ops},
        {false, sw, 1, 64, 0},
        {false, sw, 8, 64, 0},
        {false, tape::Dispatch::IfChain, 8, 64, 0},
        {false, sw, 8, 64, tape::k_logic_ops},
        {false, sw, 8, 64, tape::k_exponential_ops},
        {false, sw, 8, 64, tape::k_trigonometry_ops},
        {false, sw, 8, 64, tape::k_rounding_ops},
        {true, sw, 1, 64, tape::k_all_ops},
        {true, sw, 4, 64, tape::k_all_ops},
        {true, sw, 4, 64, 0},
    };
    for (const Variant& v : variants) {
        tape::InterpreterOptions options;
        options.dispatch = v.dispatch;
        options.unroll = v.unroll;
        options.interval_unroll = v.unroll;
        options.registers = v.registers;
        options.op_groups = v.op_groups;
        double compile_ms = 0.0;
        const host::FieldProbe probe =
            compile(gl, tape::interpreter_glsl(0, options), compile_ms, v.boxes);
        std::vector<double> ms;
        for (const tape::Tape& t : tapes) {
            const host::GlBuffer buffer = bind(gl, t, v.registers);
            ms.push_back(evaluate_ms(probe, points, v.boxes));
        }
        const double per_op = (ms[2] - ms[0]) * 1e6 / ((sizes[2] - sizes[0]) * pixels);
        char name[96];
        std::snprintf(name, sizeof name, "%s %s, unroll %d, K %d, groups %u",
                      v.boxes ? "interval" : "point", v.dispatch == sw ? "switch" : "if-chain",
                      v.unroll, v.registers, v.op_groups);
        std::printf("%-40s %10.1f %9.2f %9.2f %9.2f %12.3f\n", name, compile_ms, ms[0], ms[1],
                    ms[2], per_op);
    }
    std::vector<double> ms;
    double compile_total = 0.0;
    for (const tape::Tape& t : tapes) {
        double compile_ms = 0.0;
        const host::FieldProbe probe = compile(gl, straight_line_glsl(t), compile_ms);
        compile_total = compile_ms;
        ms.push_back(evaluate_ms(probe, points, false));
    }
    std::printf("%-40s %10.1f %9.2f %9.2f %9.2f %12.3f\n", "point straight-line GLSL (N=1024)",
                compile_total, ms[0], ms[1], ms[2],
                (ms[2] - ms[0]) * 1e6 / ((sizes[2] - sizes[0]) * pixels));

    frames(gl, 512);

    // The loop limit: a chain of n additions of 1 gives n unless the invocation's loops end
    // early (then less).
    for (const int unroll : {1, 8}) {
        tape::InterpreterOptions options;
        options.unroll = unroll;
        double compile_ms = 0.0;
        const host::FieldProbe probe = compile(gl, tape::interpreter_glsl(0, options), compile_ms);
        for (const std::size_t n : {30000u, 60000u, 70000u, 500000u, 530000u}) {
            TapeBuilder b;
            const std::uint32_t one = b.constant(1.0);
            std::uint32_t sum = b.constant(0.0);
            for (std::size_t k = 2; k < n; ++k) {
                sum = b.op(Op::Add, sum, one);
            }
            const host::GlBuffer buffer = bind(gl, b.finish(sum), 64);
            const std::optional<std::vector<float>> value =
                probe.evaluate(std::vector<glm::vec3>{glm::vec3(0.0f)}, {}, error);
            std::printf("unroll %d: a chain of %zu instructions gives %.0f (%s)\n", unroll, n,
                        value ? (*value)[0] : -1.0f,
                        value && (*value)[0] == static_cast<float>(n - 2) ? "whole" : "cut short");
        }
    }
    return 0;
}

} // namespace
} // namespace hf::test

int main(int argc, char** argv) { return hf::test::run(argc > 1 ? std::atoi(argv[1]) : 256); }
