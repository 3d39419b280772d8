// Measures, for each model named on the command line, the lowering's time and the tape's size,
// and the time of one point on the tree evaluator and on the tape's point evaluator (the same
// points of the model's box, the best of five runs). Not a test: numbers for docs/tape.md.
// Usage: tape_speed MODEL.hf...

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/gradient_evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<glm::dvec3> box_points(const hf::Bbox& box, int count) {
    std::uint64_t state = 12345;
    std::vector<glm::dvec3> points;
    for (int i = 0; i < count; ++i) {
        glm::dvec3 p;
        for (int axis = 0; axis < 3; ++axis) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
            p[axis] = box.min[axis] + u * (box.max[axis] - box.min[axis]);
        }
        points.push_back(p);
    }
    return points;
}

} // namespace

int main(int argc, char** argv) {
    constexpr int k_points = 4000;
    std::printf("%-28s %12s %14s %14s %14s %10s %14s\n", "model", "instructions", "lowering ms",
                "tree ns/point", "tape ns/point", "ns/instr", "grad ns/point");
    for (int i = 1; i < argc; ++i) {
        std::string error;
        const auto source = hf::read_source_file(argv[i], error);
        if (!source) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return 2;
        }
        hf::CompileOptions options;
        options.emit_glsl = false;
        const hf::CompileResult result = hf::compile(*source, options);
        if (!result.ok) {
            std::fprintf(stderr, "%s does not compile\n", argv[i]);
            return 1;
        }
        const std::vector<double> params = result.info.params.value_or(std::vector<double>{});
        const auto lower_start = Clock::now();
        const hf::tape::LowerResult lowered = hf::tape::lower(*result.program, params);
        const double lowering = seconds_since(lower_start);
        if (!lowered.tape) {
            std::printf("%-28s no tape: %s\n", argv[i], lowered.reason.c_str());
            continue;
        }
        const auto points = box_points(result.info.bbox.value_or(hf::Bbox{}), k_points);
        hf::Evaluator evaluator(result.program, params);
        hf::tape::PointEvaluator tape(*lowered.tape);
        // The best of five runs each: the machine is shared.
        double sink = 0.0;
        double tree = 1e30;
        double flat = 1e30;
        double gradient = 1e30;
        hf::tape::GradientEvaluator gradients(*lowered.tape);
        for (int run = 0; run < 5; ++run) {
            auto start = Clock::now();
            for (const glm::dvec3& p : points) {
                sink += evaluator.value(p);
            }
            tree = std::min(tree, seconds_since(start));
            start = Clock::now();
            for (const glm::dvec3& p : points) {
                sink -= tape.value(p);
            }
            flat = std::min(flat, seconds_since(start));
            start = Clock::now();
            for (const glm::dvec3& p : points) {
                sink += gradients.evaluate(p).gradient.x;
            }
            gradient = std::min(gradient, seconds_since(start));
        }
        const std::size_t size = lowered.tape->instructions.size();
        std::printf("%-28s %12zu %14.3f %14.1f %14.1f %10.2f %14.1f%s\n", argv[i], size,
                    lowering * 1e3, tree / k_points * 1e9, flat / k_points * 1e9,
                    flat / k_points * 1e9 / static_cast<double>(size), gradient / k_points * 1e9,
                    sink == sink ? "" : " (a point failed)");
    }
    return 0;
}
