// Every model of the repository that lowers: its tape's interval evaluator and per-box
// simplification over random boxes of its bounding box, against the tape's point values.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/diagnostics.hpp"
#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "hf2glsl/tape/simplify.hpp"
#include "tests/data_files.hpp"
#include "tests/interval/boxes.hpp"

namespace hf::tape {
namespace {

namespace fs = std::filesystem;

const fs::path k_models = HFSKETCH_MODELS_DIR;

std::vector<fs::path> model_files() {
    std::vector<fs::path> files;
    for (const fs::path& folder : {k_models, k_models / "others", k_models / "corpus"}) {
        const auto found = test::data_files(folder, ".hf");
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

class TapeIntervalModel : public ::testing::TestWithParam<fs::path> {};

TEST_P(TapeIntervalModel, BoundsAndSimplifiedSignsHoldThePointValues) {
    const fs::path& file = GetParam();
    std::string error;
    const auto source = read_source_file(file.string(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(*source, options);
    ASSERT_TRUE(result.ok) << format_diagnostics(*source, result.diagnostics);
    const LowerResult lowered =
        lower(*result.program, result.info.params.value_or(std::vector<double>{}));
    if (!lowered.tape) {
        std::cout << "[tape interval] " << file.filename().string() << ": no tape\n";
        return;
    }
    const Tape& tape = *lowered.tape;
    PointEvaluator points(tape);
    IntervalEvaluator boxes(tape);
    Simplifier simplifier(tape);
    test::HashStream hash(5);
    int outside = 0;
    int signs = 0;
    std::size_t kept = 0;
    std::string first;
    const auto boxes_of_model = test::random_boxes(result.info.bbox.value_or(Bbox{}), 120, 17);
    for (const test::Box& box : boxes_of_model) {
        const Interval r = boxes.interval(box.lo, box.hi);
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
            if (inside != short_inside) {
                if (signs++ == 0 && first.empty()) {
                    first = "sign: " + std::to_string(v) + " against " + std::to_string(s);
                }
            }
        }
    }
    std::cout << "[tape interval] " << file.filename().string() << ": " << tape.instructions.size()
              << " instructions, "
              << 100.0 * static_cast<double>(kept) /
                     static_cast<double>(boxes_of_model.size() * tape.instructions.size())
              << "% kept on average\n";
    EXPECT_EQ(outside, 0) << first;
    EXPECT_EQ(signs, 0) << first;
}

INSTANTIATE_TEST_SUITE_P(Models, TapeIntervalModel, ::testing::ValuesIn(model_files()),
                         [](const auto& test_info) {
                             const fs::path& file = test_info.param;
                             std::string name = file.parent_path().filename().string() + "_" +
                                                file.stem().string();
                             for (char& c : name) {
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             }
                             return name;
                         });

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(TapeIntervalModel);

TEST(TapeIntervalModel, TheModelsFolderIsThere) {
    test::expect_data_folder(k_models, ".hf", "the project's models");
}

} // namespace
} // namespace hf::tape
