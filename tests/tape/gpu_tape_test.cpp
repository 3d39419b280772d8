// encode_for_gpu: the words, read back by a CPU twin of the interpreter's loop (slots instead of
// registers), give PointEvaluator's values, so no slot is overwritten while it is live; and
// append_tape_code's parts of one buffer (the per-tile tapes) run from their table entries.

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/gpu_tape.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "tests/tape_builder.hpp"

namespace hf::test {
namespace {

using tape::Op;

// glsl/tape/tape_point.glsl's hf_model on the CPU, in double, with `registers` slots: the part
// `part` of the buffer `w`.
double run_words(const std::vector<std::uint32_t>& w, const tape::GpuTapeEntry& part, int registers,
                 const glm::dvec3& p) {
    std::vector<double> r(static_cast<std::size_t>(registers), 0.0);
    const std::uint32_t mask = static_cast<std::uint32_t>(registers - 1);
    const std::size_t code = 4 + 2 * static_cast<std::size_t>(w[3] + part.first);
    bool failed = false;
    for (std::uint32_t i = 0; i < part.instructions; ++i) {
        const std::uint32_t x = w[code + 2 * i];
        const std::uint32_t y = w[code + 2 * i + 1];
        const Op op = static_cast<Op>(x & 255u);
        double v = 0.0;
        const char* error = nullptr;
        if (op == Op::X || op == Op::Y || op == Op::Z) {
            v = op == Op::X ? p.x : op == Op::Y ? p.y : p.z;
        } else {
            v = tape::apply(op, std::bit_cast<float>(y), r[y & mask], r[(y >> 8) & mask],
                            r[(y >> 16) & mask], error);
        }
        const std::uint32_t guard = (x >> 16) & 255u;
        if (error != nullptr && (guard == 255u || ops::truthy(r[guard & mask]))) {
            failed = true;
        }
        r[(x >> 8) & mask] = v;
    }
    return failed ? std::nan("") : r[part.field_slot & mask];
}

double run_words(const tape::GpuTape& gpu, int registers, const glm::dvec3& p) {
    return run_words(gpu.words, tape::whole_tape_entry(gpu), registers, p);
}

// A hashed point of the cube [-1.5, 1.5]^3.
glm::dvec3 hashed_point(int k) {
    return glm::dvec3(std::sin(1.7 * k) * 1.5, std::cos(2.3 * k) * 1.5,
                      std::sin(0.37 * k + 1.0) * 1.5);
}

// The tape's values at hashed points by PointEvaluator and by its words.
void expect_words_agree(const tape::Tape& t, int registers) {
    std::string error;
    const std::optional<tape::GpuTape> gpu = tape::encode_for_gpu(t, error, registers);
    ASSERT_TRUE(gpu) << error;
    tape::PointEvaluator reference(t);
    for (int k = 0; k < 200; ++k) {
        const glm::dvec3 p = hashed_point(k);
        const double want = reference.value(p);
        const double got = run_words(*gpu, registers, p);
        if (std::isnan(want)) {
            EXPECT_TRUE(std::isnan(got)) << "point " << k;
        } else {
            // The words hold constants as float: the values agree to float rounding.
            EXPECT_NEAR(got, want, 1e-6 * (1.0 + std::abs(want))) << "point " << k;
        }
    }
}

TEST(GpuTape, sphere_union_runs_in_few_slots) {
    const tape::Tape t = sphere_union(40);
    std::string error;
    const std::optional<tape::GpuTape> gpu = tape::encode_for_gpu(t, error);
    ASSERT_TRUE(gpu) << error;
    // Depth-first: the union so far, the sphere's partial sum, and y - cy's two operands.
    EXPECT_EQ(gpu->slots_used, 4);
    EXPECT_EQ(gpu->instructions % tape::k_gpu_tape_pad, 0u);
    EXPECT_GE(gpu->instructions, t.instructions.size());
    EXPECT_EQ(gpu->words.size(), 4 + 2 * static_cast<std::size_t>(gpu->instructions));
    expect_words_agree(t, 8);
}

TEST(GpuTape, selects_and_guards_keep_their_slots) {
    TapeBuilder b;
    const std::uint32_t x = b.x();
    const std::uint32_t negative = b.op(Op::Less, x, b.constant(0.0));
    const std::uint32_t positive = b.op(Op::Not, negative);
    // sqrt(x) only where x >= 0: never fails; sqrt(-x) where x < 0 taken as well.
    const std::uint32_t root = b.op(Op::Sqrt, x, tape::k_none, tape::k_none, positive);
    const std::uint32_t mirrored =
        b.op(Op::Sqrt, b.op(Op::Neg, x), tape::k_none, tape::k_none, negative);
    const std::uint32_t pick = b.op(Op::Select, negative, mirrored, root);
    // log(y) fails where y <= 0 on the path y > 0.5 only.
    const std::uint32_t y = b.y();
    const std::uint32_t high = b.op(Op::Less, b.constant(0.5), y);
    const std::uint32_t log =
        b.op(Op::Log, b.op(Op::Sub, y, b.constant(0.25)), tape::k_none, tape::k_none, high);
    const std::uint32_t field = b.op(Op::Add, pick, b.op(Op::Select, high, log, b.constant(1.0)));
    expect_words_agree(b.finish(field), 8);
    // A failing sqrt whose guard is true somewhere.
    TapeBuilder f;
    const std::uint32_t fx = f.x();
    const std::uint32_t taken = f.op(Op::Less, fx, f.constant(0.3));
    const std::uint32_t bad = f.op(Op::Sqrt, fx, tape::k_none, tape::k_none, taken);
    expect_words_agree(f.finish(f.op(Op::Select, taken, bad, fx)), 8);
}

TEST(GpuTape, attributes_stay_live_to_the_end) {
    TapeBuilder b;
    const std::uint32_t s1 = b.op(Op::Mul, b.x(), b.constant(2.0));
    const std::uint32_t s2 = b.op(Op::Sin, b.y());
    const std::uint32_t field = b.sphere(0.0, 0.0, 0.0, 1.0);
    const tape::Tape t = b.finish(field, {s1, s2, s1});
    std::string error;
    const std::optional<tape::GpuTape> gpu = tape::encode_for_gpu(t, error);
    ASSERT_TRUE(gpu) << error;
    EXPECT_EQ(gpu->words[2], 3u);
    EXPECT_EQ(gpu->words[3], 2u);
    const std::uint32_t slot1 = gpu->words[4];
    const std::uint32_t slot2 = gpu->words[5];
    EXPECT_EQ(gpu->words[6], slot1);
    EXPECT_NE(slot1, slot2);
    EXPECT_NE(gpu->words[1], slot1);
    EXPECT_NE(gpu->words[1], slot2);
    expect_words_agree(t, 8);
}

TEST(GpuTape, too_many_live_values_are_reported) {
    // 70 spheres (16 instructions each) first, then their sum: at sphere 62's constant cy, 62
    // spheres, its (x - cx)^2 and y need the 65th slot.
    TapeBuilder b;
    std::vector<std::uint32_t> spheres;
    for (int k = 0; k < 70; ++k) {
        spheres.push_back(b.sphere(0.1 * k, 0.0, 0.0, 0.5));
    }
    std::uint32_t sum = spheres[0];
    for (int k = 1; k < 70; ++k) {
        sum = b.op(Op::Add, sum, spheres[static_cast<std::size_t>(k)]);
    }
    const tape::Tape t = b.finish(sum);
    std::string error;
    EXPECT_FALSE(tape::encode_for_gpu(t, error, 64));
    EXPECT_EQ(error, "the tape needs more than 64 registers (at instruction 997)");
    error.clear();
    EXPECT_TRUE(tape::encode_for_gpu(t, error, 128)) << error;
}

TEST(GpuTape, malformed_tapes_are_reported) {
    TapeBuilder b;
    const std::uint32_t x = b.x();
    b.op(Op::Add, x, 5);
    std::string error;
    EXPECT_FALSE(tape::encode_for_gpu(b.finish(1), error));
    EXPECT_EQ(error, "instruction 1 reads register 5, which is not defined before it");
    EXPECT_FALSE(tape::encode_for_gpu(b.finish(x), error, 48));
    EXPECT_EQ(error, "the interpreter's register file must be a power of two from 8 to 128");
}

TEST(GpuTape, appended_code_runs_from_its_entry) {
    std::string error;
    const std::optional<tape::GpuTape> whole = tape::encode_for_gpu(sphere_union(12), error, 8);
    ASSERT_TRUE(whole) << error;
    const tape::GpuTapeEntry whole_entry = tape::whole_tape_entry(*whole);
    EXPECT_EQ(whole_entry.first, 0u);
    EXPECT_EQ(whole_entry.instructions, whole->instructions);
    EXPECT_EQ(whole_entry.field_slot, whole->words[1]);
    std::vector<std::uint32_t> buffer = whole->words;
    const tape::Tape parts[] = {sphere_union(3), sphere_union(5)};
    std::vector<tape::GpuTapeEntry> entries;
    for (const tape::Tape& part : parts) {
        const std::optional<tape::GpuTapeEntry> entry =
            tape::append_tape_code(part, buffer, error, 8);
        ASSERT_TRUE(entry) << error;
        const std::optional<tape::GpuTape> own = tape::encode_for_gpu(part, error, 8);
        ASSERT_TRUE(own) << error;
        EXPECT_EQ(entry->instructions, own->instructions);
        EXPECT_EQ(entry->field_slot, own->words[1]);
        entries.push_back(*entry);
    }
    // One after the other behind the whole tape's code, which stays as it was.
    EXPECT_EQ(entries[0].first, whole->instructions);
    EXPECT_EQ(entries[1].first, whole->instructions + entries[0].instructions);
    EXPECT_EQ(buffer.size(),
              whole->words.size() +
                  2 * static_cast<std::size_t>(entries[0].instructions + entries[1].instructions));
    EXPECT_TRUE(std::equal(whole->words.begin(), whole->words.end(), buffer.begin()));
    for (std::size_t t = 0; t < 2; ++t) {
        tape::PointEvaluator reference(parts[t]);
        for (int k = 0; k < 50; ++k) {
            const glm::dvec3 p = hashed_point(k);
            const double want = reference.value(p);
            EXPECT_NEAR(run_words(buffer, entries[t], 8, p), want, 1e-6 * (1.0 + std::abs(want)))
                << "part " << t << ", point " << k;
        }
    }
    std::vector<std::uint32_t> table;
    entries[1].append_to(table);
    EXPECT_EQ(table, (std::vector<std::uint32_t>{entries[1].first, entries[1].instructions,
                                                 entries[1].field_slot, 0u}));
}

TEST(GpuTape, a_tape_that_cannot_be_encoded_appends_nothing) {
    std::string error;
    const std::optional<tape::GpuTape> whole = tape::encode_for_gpu(sphere_union(2), error, 8);
    ASSERT_TRUE(whole) << error;
    std::vector<std::uint32_t> buffer = whole->words;
    EXPECT_FALSE(tape::append_tape_code(sphere_union(2), buffer, error, 12));
    EXPECT_EQ(error, "the interpreter's register file must be a power of two from 8 to 128");
    EXPECT_EQ(buffer, whole->words);
}

} // namespace
} // namespace hf::test
