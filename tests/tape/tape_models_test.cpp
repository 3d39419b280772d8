// Every model of the repository that lowers: its tape against the tree evaluator at the model's
// reference points and at hashed points of its bounding box.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <span>
#include <sstream>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "tests/data_files.hpp"
#include "tests/tape/tape_compare.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

const fs::path k_models = HFSKETCH_MODELS_DIR;
const fs::path k_reference = HFSKETCH_REFERENCE_DIR;
const fs::path k_points = HFSKETCH_POINTS_FILE;
const fs::path k_attributes = HFSKETCH_ATTRIBUTES_DIR;
const fs::path k_spec = HFSKETCH_SPEC_VALID_DIR;

constexpr int k_hashed_points = 300;

std::vector<fs::path> model_files() {
    std::vector<fs::path> files;
    for (const fs::path& folder :
         {k_models, k_models / "others", k_models / "corpus", k_attributes, k_spec}) {
        const auto found = test::data_files(folder, ".hf");
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

// "others/csg" for models/others/csg.hf, "attributes/coloured_toy" for the attribute tests.
std::string model_name(const fs::path& file) {
    const fs::path parent = file.parent_path();
    const std::string folder = parent == k_models ? "" : parent.filename().string() + "/";
    return folder + file.stem().string();
}

std::vector<glm::dvec3> read_points(const fs::path& file) {
    std::vector<glm::dvec3> points;
    std::ifstream in(file);
    glm::dvec3 p;
    while (in >> p.x >> p.y >> p.z) {
        points.push_back(p);
    }
    return points;
}

// The points of a spec file's "-- expect value: x y z = v" lines.
std::vector<glm::dvec3> expected_points(const fs::path& file) {
    std::vector<glm::dvec3> points;
    std::ifstream in(file);
    std::string line;
    const std::string tag = "-- expect value:";
    while (std::getline(in, line)) {
        glm::dvec3 p;
        if (line.rfind(tag, 0) == 0 &&
            std::istringstream(line.substr(tag.size())) >> p.x >> p.y >> p.z) {
            points.push_back(p);
        }
    }
    return points;
}

// The model's reference points: tests/models/points.txt, tests/reference/*.pts,
// tests/attributes/*.pts and the spec files' expected values.
std::vector<glm::dvec3> reference_points(const fs::path& file) {
    if (file.parent_path() == k_spec) {
        return expected_points(file);
    }
    if (file.parent_path() != k_models) {
        const fs::path pts = file.parent_path() == k_attributes
                                 ? k_attributes / (file.stem().string() + ".pts")
                                 : k_reference / (file.stem().string() + ".pts");
        return read_points(pts);
    }
    std::vector<glm::dvec3> points;
    std::ifstream in(k_points);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string model;
        glm::dvec3 p;
        if (fields >> model >> p.x >> p.y >> p.z && model == file.filename().string()) {
            points.push_back(p);
        }
    }
    return points;
}

std::uint64_t splitmix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Points of the box from a hash of the model's name: the same points on every run.
std::vector<glm::dvec3> hashed_points(const std::string& name, const Bbox& box) {
    std::uint64_t state = std::hash<std::string>{}(name);
    std::vector<glm::dvec3> points;
    for (int i = 0; i < k_hashed_points; ++i) {
        glm::dvec3 p;
        for (int axis = 0; axis < 3; ++axis) {
            const double u = static_cast<double>(splitmix(state) >> 11) * 0x1.0p-53;
            p[axis] = box.min[axis] + u * (box.max[axis] - box.min[axis]);
        }
        points.push_back(p);
    }
    return points;
}

class TapeModel : public ::testing::TestWithParam<fs::path> {};

TEST_P(TapeModel, TapeMatchesTheEvaluator) {
    const fs::path& file = GetParam();
    const std::string name = model_name(file);
    std::string error;
    const auto source = read_source_file(file.string(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(*source, options);
    ASSERT_TRUE(result.ok) << format_diagnostics(*source, result.diagnostics);
    const std::vector<double> params = result.info.params.value_or(std::vector<double>{});
    const tape::LowerResult lowered = tape::lower(*result.program, params);
    if (!lowered.tape) {
        std::cout << "[tape] " << name << ": no tape: " << lowered.reason << "\n";
        EXPECT_FALSE(lowered.reason.empty());
        return;
    }
    Evaluator evaluator(result.program, params);
    tape::PointEvaluator tape(*lowered.tape);
    std::vector<glm::dvec3> points = reference_points(file);
    const auto hashed = hashed_points(name, result.info.bbox.value_or(Bbox{}));
    points.insert(points.end(), hashed.begin(), hashed.end());
    test::TapeComparison comparison;
    test::compare_tape(evaluator, tape, points, comparison);
    std::cout << "[tape] " << name << ": " << lowered.tape->instructions.size() << " instructions; "
              << comparison.points << " points, " << comparison.failed << " failing, "
              << comparison.not_bit_equal << " not bit-equal\n";
    EXPECT_EQ(comparison.mismatches, 0) << name << " " << comparison.first_mismatch;
    // The batch form gives value()'s numbers and failures, in batches of 7 (one lane short).
    int batch_mismatches = 0;
    for (std::size_t first = 0; first < points.size(); first += 7) {
        const std::size_t n = std::min<std::size_t>(7, points.size() - first);
        std::array<double, tape::PointEvaluator::k_batch> batch{};
        tape.values(std::span<const glm::dvec3>(points).subspan(first, n), batch);
        for (std::size_t l = 0; l < n; ++l) {
            const double single = tape.value(points[first + l]);
            const bool same = std::isnan(single) ? std::isnan(batch[l]) : batch[l] == single;
            batch_mismatches += same ? 0 : 1;
        }
    }
    EXPECT_EQ(batch_mismatches, 0) << name << ": PointEvaluator::values against value()";
    // models/, models/others/ and tests/spec/valid/ have reference points for every model (the
    // corpus has none, tests/attributes/ for some).
    if (file.parent_path() == k_models || file.parent_path() == k_models / "others" ||
        file.parent_path() == k_spec) {
        EXPECT_GT(comparison.points, k_hashed_points) << name << ": no reference points";
    }
}

INSTANTIATE_TEST_SUITE_P(Models, TapeModel, ::testing::ValuesIn(model_files()),
                         [](const auto& test_info) {
                             std::string name = model_name(test_info.param);
                             for (char& c : name) {
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             }
                             return name;
                         });

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(TapeModel);

TEST(TapeModel, TheModelFoldersAreThere) {
    test::expect_data_folder(k_models, ".hf", "the project's models");
    test::expect_data_folder(k_attributes, ".hf", "the attribute test models");
    test::expect_data_folder(k_spec, ".hf", "the spec files of valid programs");
}

} // namespace
} // namespace hf
