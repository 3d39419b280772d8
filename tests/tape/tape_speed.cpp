// Measures, for each model named on the command line, the lowering's time and the tape's size,
// the time of one point on the tree evaluator and on the tape's point evaluator (the same
// points of the model's box, the best of five runs), and the time of one box of the tape's
// interval evaluator and simplifier over boxes of a few sizes. Not a test: numbers for
// docs/tape.md. Usage: tape_speed MODEL.hf...

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/gradient_evaluator.hpp"
#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "hf2glsl/tape/simplify.hpp"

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

struct Box {
    glm::dvec3 lo;
    glm::dvec3 hi;
};

/// `count` points of the model's surface: bisections of the segments between the hashed points
/// of the box whose ends have different signs (the CPU marching descends the boxes there).
std::vector<glm::dvec3> surface_points(hf::tape::PointEvaluator& tape, const hf::Bbox& box,
                                       int count) {
    const auto inside = [&](const glm::dvec3& p) { return tape.value(p) >= 0.0; };
    const std::vector<glm::dvec3> points = box_points(box, 64 * count);
    std::vector<glm::dvec3> surface;
    for (std::size_t i = 0; i + 1 < points.size() && surface.size() < std::size_t(count); ++i) {
        glm::dvec3 a = points[i];
        glm::dvec3 b = points[i + 1];
        const bool a_inside = inside(a);
        if (a_inside == inside(b)) {
            continue;
        }
        for (int step = 0; step < 40; ++step) {
            const glm::dvec3 m = 0.5 * (a + b);
            (inside(m) == a_inside ? a : b) = m;
        }
        surface.push_back(a);
    }
    return surface;
}

/// Boxes of one size around `centres`: `fraction` of the bbox's extent on x and y; on z
/// `z_fraction`, or the whole depth when that is 1.
std::vector<Box> boxes_of_size(const hf::Bbox& box, const std::vector<glm::dvec3>& centres,
                               double fraction, double z_fraction) {
    std::vector<Box> boxes;
    const glm::dvec3 extent(box.max[0] - box.min[0], box.max[1] - box.min[1],
                            box.max[2] - box.min[2]);
    const glm::dvec3 half = 0.5 * glm::dvec3(fraction, fraction, z_fraction) * extent;
    for (glm::dvec3 centre : centres) {
        if (z_fraction >= 1.0) {
            centre.z = 0.5 * (box.min[2] + box.max[2]);
        }
        boxes.push_back({centre - half, centre + half});
    }
    return boxes;
}

/// The box sizes of the interval and simplify table: the 64- and 16-pixel columns through
/// the bbox of a 600x600 picture (the tile tapes' boxes), and cubes of 1/64 and 1/1024 of it
/// around points of the surface (the sizes of the CPU marching's descent).
struct BoxSize {
    const char* name;
    double fraction;
    double z_fraction;
};
constexpr BoxSize k_box_sizes[] = {{"column64", 64.0 / 600.0, 1.0},
                                   {"column16", 16.0 / 600.0, 1.0},
                                   {"cube/64", 1.0 / 64.0, 1.0 / 64.0},
                                   {"cube/1024", 1.0 / 1024.0, 1.0 / 1024.0}};

/// Best of five runs of `f` over `boxes`, in ns a box.
template <class F> double ns_per_box(const std::vector<Box>& boxes, F f) {
    double best = 1e30;
    for (int run = 0; run < 5; ++run) {
        const auto start = Clock::now();
        for (const Box& b : boxes) {
            f(b);
        }
        best = std::min(best, seconds_since(start));
    }
    return best / static_cast<double>(boxes.size()) * 1e9;
}

/// The interval and simplify rows of one model.
void print_boxes(const char* name, const hf::tape::Tape& tape, const hf::Bbox& bbox) {
    constexpr int k_boxes = 400;
    const auto size = static_cast<double>(tape.instructions.size());
    hf::tape::IntervalEvaluator intervals(tape);
    hf::tape::Simplifier simplifier(tape);
    hf::tape::PointEvaluator points(tape);
    const std::vector<glm::dvec3> surface = surface_points(points, bbox, k_boxes);
    for (const BoxSize& s : k_box_sizes) {
        const std::vector<Box> boxes = boxes_of_size(bbox, surface, s.fraction, s.z_fraction);
        double sink = 0.0;
        const double interval =
            ns_per_box(boxes, [&](const Box& b) { sink += intervals.interval(b.lo, b.hi).hi; });
        std::size_t kept = 0;
        const double simplify = ns_per_box(boxes, [&](const Box& b) {
            simplifier.simplify(b.lo, b.hi);
            kept += simplifier.kept();
        });
        std::printf("%-28s %-10s %14.1f %10.2f %14.1f %10.2f %8.1f%s\n", name, s.name, interval,
                    interval / size, simplify, simplify / size,
                    100.0 * static_cast<double>(kept) /
                        (5.0 * static_cast<double>(boxes.size()) * size),
                    sink == sink ? "" : " (NaN)");
    }
}

} // namespace

int main(int argc, char** argv) {
    constexpr int k_points = 4000;
    struct Lowered {
        const char* name;
        hf::tape::Tape tape;
        hf::Bbox bbox;
    };
    std::vector<Lowered> tapes;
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
        tapes.push_back({argv[i], *lowered.tape, result.info.bbox.value_or(hf::Bbox{})});
    }
    std::printf("\n%-28s %-10s %14s %10s %14s %10s %8s\n", "model", "boxes", "interval ns/box",
                "ns/instr", "simplify ns/box", "ns/instr", "kept %");
    for (const Lowered& l : tapes) {
        print_boxes(l.name, l.tape, l.bbox);
    }
    return 0;
}
