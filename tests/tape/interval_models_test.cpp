// Every model that lowers (the models' folders, the valid spec programs, models/corpus/): its
// tape's interval evaluator and per-box simplification over random boxes of its bounding box,
// against the tape's point values; its interval hints never loosen a bound.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "hf2glsl/tape/simplify.hpp"
#include "tests/data_files.hpp"
#include "tests/gpu/model_cases.hpp"
#include "tests/interval/boxes.hpp"

namespace hf::tape {
namespace {

std::vector<test::ModelCase> model_cases() {
    std::vector<test::ModelCase> cases = test::all_model_cases();
    const std::filesystem::path corpus = std::filesystem::path(HFSKETCH_MODELS_DIR) / "corpus";
    for (const std::filesystem::path& file : test::data_files(corpus, ".hf")) {
        cases.push_back({"corpus_" + file.stem().string(), file, ""});
    }
    return cases;
}

class TapeIntervalModel : public ::testing::TestWithParam<test::ModelCase> {};

TEST_P(TapeIntervalModel, BoundsAndSimplifiedSignsHoldThePointValues) {
    const test::CompiledCase model = test::compile_case(GetParam(), false);
    ASSERT_TRUE(model.error.empty()) << model.error;
    const CompileResult& result = model.compiled;
    const LowerResult lowered =
        lower(*result.program, result.info.params.value_or(std::vector<double>{}));
    if (!lowered.tape) {
        std::cout << "[tape interval] " << GetParam().name << ": no tape\n";
        return;
    }
    const Tape& tape = *lowered.tape;
    PointEvaluator points(tape);
    IntervalEvaluator boxes(tape);
    Tape bare = tape;
    bare.hints.clear();
    IntervalEvaluator unhinted(bare);
    Simplifier simplifier(tape);
    test::HashStream hash(5);
    int outside = 0;
    int signs = 0;
    int looser = 0;
    std::size_t kept = 0;
    std::string first;
    const auto model_boxes = test::random_boxes(result.info.bbox.value_or(Bbox{}), 120, 17);
    for (const test::Box& box : model_boxes) {
        const Interval r = boxes.interval(box.lo, box.hi);
        const Interval without = unhinted.interval(box.lo, box.hi);
        if (!(without.lo <= r.lo && r.hi <= without.hi) && looser++ == 0 && first.empty()) {
            first = "hints looser: [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) +
                    "] against [" + std::to_string(without.lo) + ", " + std::to_string(without.hi) +
                    "]";
        }
        const Tape simplified = simplifier.simplify(box.lo, box.hi);
        kept += simplifier.kept();
        PointEvaluator short_points(simplified);
        for (const glm::dvec3& p : test::box_samples(box, 8, hash)) {
            const double v = points.value(p);
            const bool failed = points.last_error() != nullptr;
            if ((!failed && !std::isnan(v) && !(r.lo <= v && v <= r.hi)) ||
                (boxes.all_failed() && !failed)) {
                if (outside++ == 0) {
                    first = std::to_string(v) + " outside [" + std::to_string(r.lo) + ", " +
                            std::to_string(r.hi) + "]";
                }
            }
            const double s = short_points.value(p);
            const bool inside = !failed && v >= 0.0;
            const bool short_inside = short_points.last_error() == nullptr && s >= 0.0;
            if (inside != short_inside && signs++ == 0 && first.empty()) {
                first = "sign: " + std::to_string(v) + " against " + std::to_string(s);
            }
        }
    }
    std::cout << "[tape interval] " << GetParam().name << ": " << tape.instructions.size()
              << " instructions, "
              << 100.0 * static_cast<double>(kept) /
                     static_cast<double>(model_boxes.size() * tape.instructions.size())
              << "% kept on average\n";
    EXPECT_EQ(outside, 0) << first;
    EXPECT_EQ(signs, 0) << first;
    EXPECT_EQ(looser, 0) << first;
}

std::string case_name(const testing::TestParamInfo<test::ModelCase>& info) {
    return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Models, TapeIntervalModel, testing::ValuesIn(model_cases()), case_name);

TEST(ModelFolders, exist) { test::expect_model_folders(); }

} // namespace
} // namespace hf::tape
