// The tape interpreter shader (glsl/tape/) on hand-built tapes through the field probe: its
// hf_model equals PointEvaluator's values (and fails at the same points), its
// hf_model_interval holds PointEvaluator's values at points of each box, and its
// hf_model_attributes gives PointEvaluator's s. The probes are compiled once for every tape.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/tape/gpu_tape.hpp"
#include "hf2glsl/tape/interpreter_glsl.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "host/field_probe.hpp"
#include "host/gl/tape_buffer.hpp"
#include "tests/gpu/backends.hpp"
#include "tests/tape_builder.hpp"

namespace hf::test {
namespace {

using tape::Op;

constexpr int k_s_length = 3;

// A hashed coordinate in [-2.5, 2.5], as float.
float hashed(std::uint32_t k) {
    k = (k ^ 61u) ^ (k >> 16);
    k *= 9u;
    k ^= k >> 4;
    k *= 0x27d4eb2du;
    k ^= k >> 15;
    return static_cast<float>(static_cast<double>(k) / 4294967295.0 * 5.0 - 2.5);
}

std::vector<glm::vec3> hashed_points(int count, std::uint32_t seed) {
    std::vector<glm::vec3> points;
    for (int i = 0; i < count; ++i) {
        const std::uint32_t k = seed * 7919u + 3u * static_cast<std::uint32_t>(i);
        points.emplace_back(hashed(k), hashed(k + 1), hashed(k + 2));
    }
    return points;
}

class TapeInterpreterTest : public testing::Test {
  protected:
    static void SetUpTestSuite() {
        std::string error;
        context_ = create_context(Backend::Egl, error);
        ASSERT_NE(context_, nullptr) << error;
    }

    // The probes, each compiled when a test first needs it (llvmpipe takes seconds for a cold
    // interpreter) and then kept for every tape.
    static const host::FieldProbe& point_probe() { return probe(points_, 0); }
    static const host::FieldProbe& interval_probe() { return probe(boxes_, 1); }
    static const host::FieldProbe& attribute_probe() { return probe(attributes_, 2); }

    static const host::FieldProbe& probe(std::optional<host::FieldProbe>& slot, int kind) {
        if (!slot) {
            std::string error;
            const std::string glsl = tape::interpreter_glsl(kind == 2 ? k_s_length : 0);
            slot = kind == 0   ? host::FieldProbe::create(gl(), glsl, error)
                   : kind == 1 ? host::FieldProbe::create_interval(gl(), glsl, error)
                               : host::FieldProbe::create_attributes(gl(), glsl, error);
            if (!slot) {
                ADD_FAILURE() << error;
                std::abort();
            }
        }
        return *slot;
    }

    static void TearDownTestSuite() {
        buffer_.reset();
        points_.reset();
        boxes_.reset();
        attributes_.reset();
        context_.reset();
    }

    static const host::GlFunctions& gl() { return context_->gl(); }

    // Binds `t`'s words for the next evaluations.
    static void use(const tape::Tape& t) {
        std::string error;
        const std::optional<tape::GpuTape> words = tape::encode_for_gpu(t, error);
        ASSERT_TRUE(words) << error;
        buffer_ = host::create_tape_buffer(gl(), words->words);
        host::bind_tape_buffer(gl(), buffer_);
    }

    static std::vector<float> values(const tape::Tape& t, const std::vector<glm::vec3>& points) {
        use(t);
        std::string error;
        std::optional<std::vector<float>> out = point_probe().evaluate(points, {}, error);
        EXPECT_TRUE(out) << error;
        return out.value_or(std::vector<float>(points.size(), 0.0f));
    }

    static std::vector<glm::vec2> intervals(const tape::Tape& t, const std::vector<glm::vec3>& lo,
                                            const std::vector<glm::vec3>& hi) {
        use(t);
        std::string error;
        std::optional<std::vector<glm::vec2>> out =
            interval_probe().evaluate_boxes(lo, hi, {}, error);
        EXPECT_TRUE(out) << error;
        return out.value_or(std::vector<glm::vec2>(lo.size(), glm::vec2(0.0f)));
    }

    static inline std::unique_ptr<host::GlContext> context_;
    static inline std::optional<host::FieldProbe> points_;
    static inline std::optional<host::FieldProbe> boxes_;
    static inline std::optional<host::FieldProbe> attributes_;
    static inline host::GlBuffer buffer_;
};

// How near the shader's float value must be to PointEvaluator's double one: `relative` times
// (1 + |v|), and for tan times (1 + v^2) (its error grows as 1 / cos^2 near a pole).
double tolerance(Op op, double v) {
    const double relative = 2e-5;
    return op == Op::Tan ? relative * (1.0 + v * v) : relative * (1.0 + std::abs(v));
}

// The shader's values at `points` against PointEvaluator's; returns how many points failed.
int expect_values_agree(const tape::Tape& t, Op op, const std::vector<glm::vec3>& points,
                        const std::vector<float>& got, const std::string& what) {
    tape::PointEvaluator reference(t);
    int failed = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double want = reference.value(glm::dvec3(points[i]));
        const std::string where = what + " at point " + std::to_string(i) + " (" +
                                  std::to_string(points[i].x) + ", " + std::to_string(points[i].y) +
                                  ", " + std::to_string(points[i].z) + ")";
        if (std::isnan(want)) {
            ++failed;
            EXPECT_TRUE(std::isnan(got[i])) << where << ": " << got[i] << ", not failed";
        } else {
            EXPECT_NEAR(got[i], want, tolerance(op, want)) << where;
        }
    }
    return failed;
}

// A tape of `op` on x, y and z (as many as it reads): every op of HF_TAPE_OPS.
std::vector<std::pair<Op, tape::Tape>> one_op_tapes() {
    std::vector<std::pair<Op, tape::Tape>> out;
#define HF_TAPE_CASE(name, spelling, operands, fails)                                              \
    {                                                                                              \
        TapeBuilder b;                                                                             \
        const std::uint32_t x = b.x();                                                             \
        const std::uint32_t y = b.y();                                                             \
        const std::uint32_t z = b.z();                                                             \
        const std::uint32_t r = Op::name == Op::Constant ? b.constant(0.7)                         \
                                : Op::name == Op::X      ? x                                       \
                                : Op::name == Op::Y      ? y                                       \
                                : Op::name == Op::Z                                                \
                                    ? z                                                            \
                                    : b.op(Op::name, x, operands > 1 ? y : tape::k_none,           \
                                           operands > 2 ? z : tape::k_none);                       \
        out.emplace_back(Op::name, b.finish(r));                                                   \
    }
    HF_TAPE_OPS(HF_TAPE_CASE)
#undef HF_TAPE_CASE
    return out;
}

TEST_F(TapeInterpreterTest, every_op_matches_the_point_evaluator) {
    const std::vector<glm::vec3> points = hashed_points(1024, 1);
    for (const auto& [op, t] : one_op_tapes()) {
        const std::vector<float> got = values(t, points);
        const int failed = expect_values_agree(t, op, points, got, tape::op_name(op));
        // The ops that can fail do at some of these points (FailIf, Div and Tan need none).
        if (op == Op::Sqrt || op == Op::Log || op == Op::Asin || op == Op::Pow) {
            EXPECT_GT(failed, 0) << tape::op_name(op);
        }
    }
}

TEST_F(TapeInterpreterTest, whole_powers_match_the_point_evaluator) {
    // The interpreter's loop-free hf_power (glsl/tape/tape_power.glsl) by products up to 4,
    // by squaring above, through exp2 beyond 2^16.
    const std::vector<glm::vec3> points = hashed_points(1024, 7);
    for (const double e : {0.0, 3.0, 4.0, 7.0, -5.0, 20.0, 100001.0}) {
        TapeBuilder b;
        // x / 2.5 keeps x^100001 finite, and some of it away from 0.
        const std::uint32_t base =
            e > 1000.0 ? b.op(Op::Add, b.constant(1.0), b.op(Op::Mul, b.x(), b.constant(1e-6)))
                       : b.x();
        const tape::Tape t = b.finish(b.op(Op::Pow, base, b.constant(e)));
        // The float base 1 + x 1e-6 is a rounding (2^-24) away from the double one, which
        // x^e multiplies by |e|.
        const double base_error = e > 1000.0 ? 2.0 * e * std::ldexp(1.0, -24) : 0.0;
        tape::PointEvaluator reference(t);
        const std::vector<float> got = values(t, points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double want = reference.value(glm::dvec3(points[i]));
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(got[i])) << "x^" << e << " at point " << i;
            } else {
                EXPECT_NEAR(got[i], want, (2e-5 + base_error) * (1.0 + std::abs(want)))
                    << "x^" << e << " at point " << i;
            }
        }
    }
}

TEST_F(TapeInterpreterTest, sphere_union_matches_the_point_evaluator) {
    const std::vector<glm::vec3> points = hashed_points(4096, 2);
    const tape::Tape t = sphere_union(40);
    expect_values_agree(t, Op::Union, points, values(t, points), "union of 40 spheres");
}

// sqrt(x) where x < 0.3 (taken at x < 0: fails there), sqrt(x) where x >= 0 (untaken where it
// would fail), an unguarded fail_if(x < -2), and log(y - 0.25) only on y > 0.5.
std::vector<std::pair<std::string, tape::Tape>> guarded_tapes() {
    std::vector<std::pair<std::string, tape::Tape>> out;
    {
        TapeBuilder b;
        const std::uint32_t x = b.x();
        const std::uint32_t taken = b.op(Op::Less, x, b.constant(0.3));
        const std::uint32_t root = b.op(Op::Sqrt, x, tape::k_none, tape::k_none, taken);
        out.emplace_back("sqrt on a taken branch", b.finish(b.op(Op::Select, taken, root, x)));
    }
    {
        TapeBuilder b;
        const std::uint32_t x = b.x();
        const std::uint32_t negative = b.op(Op::Less, x, b.constant(0.0));
        const std::uint32_t root =
            b.op(Op::Sqrt, x, tape::k_none, tape::k_none, b.op(Op::Not, negative));
        out.emplace_back("sqrt on an untaken branch",
                         b.finish(b.op(Op::Select, negative, b.op(Op::Neg, x), root)));
    }
    {
        TapeBuilder b;
        const std::uint32_t x = b.x();
        const std::uint32_t fail = b.op(Op::FailIf, b.op(Op::Less, x, b.constant(-2.0)));
        out.emplace_back("fail_if", b.finish(b.op(Op::Add, b.sphere(0.0, 0.0, 0.0, 2.0), fail)));
    }
    {
        TapeBuilder b;
        const std::uint32_t y = b.y();
        const std::uint32_t high = b.op(Op::Less, b.constant(0.5), y);
        const std::uint32_t log =
            b.op(Op::Log, b.op(Op::Sub, y, b.constant(0.25)), tape::k_none, tape::k_none, high);
        out.emplace_back("log on a branch",
                         b.finish(b.op(Op::Select, high, log, b.sphere(0.0, 0.0, 0.0, 1.0))));
    }
    return out;
}

TEST_F(TapeInterpreterTest, guards_fail_where_the_point_evaluator_fails) {
    const std::vector<glm::vec3> points = hashed_points(1024, 3);
    const std::vector<int> expected_failures_some = {1, 0, 1, 0};
    const auto tapes = guarded_tapes();
    for (std::size_t k = 0; k < tapes.size(); ++k) {
        const auto& [what, t] = tapes[k];
        const int failed = expect_values_agree(t, Op::Select, points, values(t, points), what);
        EXPECT_EQ(failed > 0, expected_failures_some[k] == 1) << what << ": " << failed;
    }
}

TEST_F(TapeInterpreterTest, attributes_match_the_point_evaluator) {
    TapeBuilder b;
    const std::uint32_t s1 = b.op(Op::Mul, b.x(), b.constant(2.0));
    const std::uint32_t s2 = b.op(Op::Sin, b.y());
    const tape::Tape t = b.finish(b.sphere(0.0, 0.0, 0.0, 1.0), {s1, s2, s1});
    use(t);
    const std::vector<glm::vec3> points = hashed_points(256, 4);
    std::string error;
    const std::optional<std::vector<float>> s =
        attribute_probe().evaluate_attributes(points, {}, k_s_length, error);
    ASSERT_TRUE(s) << error;
    tape::PointEvaluator reference(t);
    for (std::size_t i = 0; i < points.size(); ++i) {
        reference.value(glm::dvec3(points[i]));
        for (std::size_t k = 0; k < 3; ++k) {
            const double want = reference.attributes()[k];
            EXPECT_NEAR((*s)[i * k_s_length + k], want, 2e-5 * (1.0 + std::abs(want)))
                << "s[" << k + 1 << "] at point " << i;
        }
    }
}

// Boxes around hashed centres, of half sizes 0.01, 0.3 and 1.5; `samples` points of each (its
// corners, its centre and hashed points inside).
struct Boxes {
    std::vector<glm::vec3> lo;
    std::vector<glm::vec3> hi;
    std::vector<std::vector<glm::dvec3>> samples;
};

Boxes hashed_boxes(int count) {
    Boxes out;
    const float halves[] = {0.01f, 0.3f, 1.5f};
    const std::vector<glm::vec3> centres = hashed_points(count, 5);
    const std::vector<glm::vec3> inside = hashed_points(count * 8, 6);
    for (int i = 0; i < count; ++i) {
        const glm::vec3 h(halves[i % 3]);
        const glm::vec3 lo = centres[static_cast<std::size_t>(i)] - h;
        const glm::vec3 hi = centres[static_cast<std::size_t>(i)] + h;
        out.lo.push_back(lo);
        out.hi.push_back(hi);
        std::vector<glm::dvec3> samples;
        for (int corner = 0; corner < 8; ++corner) {
            samples.emplace_back((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                                 (corner & 4) ? hi.z : lo.z);
        }
        samples.emplace_back(glm::dvec3(lo + hi) * 0.5);
        for (int k = 0; k < 8; ++k) {
            // inside[] is in [-2.5, 2.5]^3: mapped into the box.
            const glm::dvec3 u =
                glm::dvec3(inside[static_cast<std::size_t>(i * 8 + k)]) / 5.0 + 0.5;
            samples.push_back(glm::dvec3(lo) + u * glm::dvec3(hi - lo));
        }
        out.samples.push_back(samples);
    }
    return out;
}

// `got`, hf_model_interval of `t` over `boxes`, holds PointEvaluator's value at every sample of
// each box (within 1e-6 (1 + |v|) for the double-versus-float rounding of the samples' own values);
// where it says every point fails, every sample fails. Returns how many boxes had finite bounds.
int expect_intervals_hold(const tape::Tape& t, const Boxes& boxes,
                          const std::vector<glm::vec2>& got, const std::string& what,
                          double absolute_slack = 0.0) {
    tape::PointEvaluator reference(t);
    int finite = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        const glm::vec2 r = got[i];
        const bool all_failed = std::isinf(r.x) && r.x < 0 && std::isinf(r.y) && r.y < 0;
        finite += std::isfinite(r.x) && std::isfinite(r.y) ? 1 : 0;
        for (const glm::dvec3& p : boxes.samples[i]) {
            const double v = reference.value(p);
            if (all_failed) {
                EXPECT_TRUE(std::isnan(v)) << what << ": box " << i << " all failed, " << v;
            } else if (!std::isnan(v)) {
                const double slack = 1e-6 * (1.0 + std::abs(v)) + absolute_slack;
                EXPECT_TRUE(r.x - slack <= v && v <= r.y + slack)
                    << what << ": box " << i << " [" << r.x << ", " << r.y << "] misses " << v;
            }
        }
    }
    return finite;
}

TEST_F(TapeInterpreterTest, intervals_hold_the_point_values) {
    const Boxes boxes = hashed_boxes(300);
    const auto hold = [&](const tape::Tape& t, const std::string& what) {
        return expect_intervals_hold(t, boxes, intervals(t, boxes.lo, boxes.hi), what);
    };
    for (const auto& [op, t] : one_op_tapes()) {
        // iv_math.glsl's asin and acos bound Mesa's asin and acos, which are off by up to 3e-4
        // (core.glsl's hf_asin says so), with a widening of 64 float steps only: the GLSL path
        // has the same bounds, which miss the exact values by up to 1e-4 here.
        const bool loose = op == Op::Asin || op == Op::Acos;
        expect_intervals_hold(t, boxes, intervals(t, boxes.lo, boxes.hi), tape::op_name(op),
                              loose ? 4e-4 : 0.0);
    }
    for (const auto& [what, t] : guarded_tapes()) {
        hold(t, what);
    }
    // The union's bounds are finite everywhere: an informative interval, not unknown.
    EXPECT_EQ(hold(sphere_union(40), "union of 40 spheres"), 300);
}

TEST_F(TapeInterpreterTest, start_and_length_run_a_part_of_the_tape) {
    // Instructions 0 to 15 fail everywhere; 16 to 31 compute x + 1 on their own.
    TapeBuilder b;
    b.op(Op::FailIf, b.constant(1.0));
    while (b.finish(0).instructions.size() < 16) {
        b.constant(0.0);
    }
    const std::uint32_t field = b.op(Op::Add, b.x(), b.constant(1.0));
    const tape::Tape t = b.finish(field);
    const std::vector<glm::vec3> points = hashed_points(64, 8);
    for (const float v : values(t, points)) {
        EXPECT_TRUE(std::isnan(v)) << v;
    }
    // hf_model of the same interpreter, run from instruction 16 for 16 instructions.
    const std::string glsl = "#define hf_model hf_tape_whole_model\n" + tape::interpreter_glsl(0) +
                             "#undef hf_model\n"
                             "float hf_model(vec3 p) {\n"
                             "    hf_tape_start = 16u;\n"
                             "    hf_tape_length = 16u;\n"
                             "    return hf_tape_whole_model(p);\n"
                             "}\n";
    std::string error;
    const std::optional<host::FieldProbe> part = host::FieldProbe::create(gl(), glsl, error);
    ASSERT_TRUE(part) << error;
    use(t);
    const std::optional<std::vector<float>> got = part->evaluate(points, {}, error);
    ASSERT_TRUE(got) << error;
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_EQ((*got)[i], points[i].x + 1.0f) << "point " << i;
    }
}

TEST_F(TapeInterpreterTest, giving_up_makes_one_register_unknown) {
    // x^y gives up for a box (its exponent is not one number), but the select never takes it.
    TapeBuilder b;
    const std::uint32_t x = b.x();
    const std::uint32_t power = b.op(Op::Pow, x, b.y());
    const tape::Tape t = b.finish(b.op(Op::Select, b.constant(0.0), power, x));
    const std::vector<glm::vec2> r =
        intervals(t, {glm::vec3(0.5f, 1.0f, 0.0f)}, {glm::vec3(0.75f, 2.0f, 1.0f)});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_LE(r[0].x, 0.5f);
    EXPECT_GT(r[0].x, 0.49f);
    EXPECT_GE(r[0].y, 0.75f);
    EXPECT_LT(r[0].y, 0.76f);
}

} // namespace
} // namespace hf::test
