// Every row of the built-in table, evaluated by the CPU evaluator and in GLSL (through EGL) at
// 1024 random argument sets: 4 call shapes (array lengths from a random N, arrays shared between
// parameters or not) of 256 argument sets each. Each shape is one generated model that reads its
// arguments from u_a: the point's x picks the argument set, so one draw evaluates many sets, and
// its y picks what the model returns, the call's value (0) or an element of an array the
// function writes into, after the call (1, 2, ...).
//
// Agreement: NaN (a failed evaluation) on both sides agrees, and so do infinities of the same
// sign, or GPU infinity where the CPU value is beyond float range. Otherwise |gpu - cpu| must be
// at most the sum of
// - 1e-4 max(1, |cpu|) (a float evaluation of a library function keeps about 4 digits, as
//   tests/gpu/eval_agreement.hpp), times M / 100 where the set's largest argument M is above 100
//   (its float rounding, 2^-24 M, is then what cancellations leave of the result);
// - 16 times the CPU's own spread when every non-integer argument is moved by about 8 float steps
//   (relative 2^-20): where a function is that sensitive to its arguments, a float evaluation
//   cannot do better;
// - 64 FLT_EPSILON M^2: the library computes squared distances, times squared widths (up to 2^2
//   here), and 16 float steps (2^-23 relative) of those, 4 M^2, is what a float result keeps.
// Sets of ordinary arguments (|v| <= 4) are thus held to about 2e-4. Where the spread changes
// whether the CPU fails, either side may fail; in a set with a huge argument (1e3 to 1e4) a GPU
// NaN or infinity where the CPU has a value is an intermediate beyond float range (a square, an
// exponential), not compared. The seeds are fixed (one per row, from its name); a failure prints
// the seed, the shape, the argument set and the generated model.

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "host/field_probe.hpp"
#include "tests/gpu/backends.hpp"

namespace hf::test {
namespace {

constexpr std::uint32_t k_seed = 20261218;
constexpr int k_shapes = 4;
constexpr int k_sets_per_shape = 256;
/// Elements of u_a per draw (argument sets per draw = this / arguments per set).
constexpr int k_params_per_draw = 1024;
constexpr double k_relative = 1e-4;
/// FLT_EPSILON times the square of the largest argument allowed (see the top of this file).
constexpr double k_square_steps = 64.0;
/// The huge arguments start here.
constexpr double k_huge = 1e3;
constexpr double k_spread_factor = 16.0;
constexpr double k_perturbation = 1.0 / 1048576.0;
constexpr int k_perturbations = 3;
constexpr int k_reported = 5;

/// std::mt19937 bits mapped by hand (the standard distributions differ between libraries).
class Random {
  public:
    explicit Random(std::uint32_t seed) : bits_(seed) {}
    double unit() { return static_cast<double>(bits_() >> 8) / 16777216.0; }
    int below(int n) { return static_cast<int>(unit() * n); }
    bool chance(double p) { return unit() < p; }

  private:
    std::mt19937 bits_;
};

/// FNV-1a of a name: each row's seed does not depend on the table's order.
std::uint32_t name_hash(std::string_view name) {
    std::uint32_t hash = 2166136261u;
    for (const char c : name) {
        hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
    }
    return hash;
}

/// The array lengths of a call and which parameters share an array.
struct CallShape {
    /// Per parameter: the distinct array it is passed (-1 for a Real parameter).
    std::vector<int> array_of;
    /// Length of each distinct array.
    std::vector<int> lengths;
    /// Per distinct array: whether the function writes into it.
    std::vector<bool> written;
};

/// Shape `index` of `builtin`: 0 and 3 share no array, 1 shares every array with the first of
/// the same length, 2 shares each with an earlier one of the same length half of the time.
CallShape call_shape(const Builtin& builtin, int index, Random& random) {
    const int n = index == 0 ? 1 : 1 + random.below(index == 3 ? 4 : 3);
    CallShape shape;
    std::vector<int> param_length;
    for (const ParamSpec& param : builtin.params) {
        if (param.kind != ArgKind::Array) {
            shape.array_of.push_back(-1);
            continue;
        }
        const ArrayLength& rule = param.length;
        int length = rule.any ? 3 + random.below(10) : rule.per_n * n + rule.extra;
        if (rule.at_least) {
            length += random.below(3);
        }
        int array = -1;
        for (std::size_t i = 0; i < shape.lengths.size(); ++i) {
            if (shape.lengths[i] == length && (index == 1 || (index == 2 && random.chance(0.5)))) {
                array = static_cast<int>(i);
                break;
            }
        }
        if (array < 0) {
            array = static_cast<int>(shape.lengths.size());
            shape.lengths.push_back(length);
            shape.written.push_back(false);
        }
        shape.written[static_cast<std::size_t>(array)] =
            shape.written[static_cast<std::size_t>(array)] || param.mutated;
        shape.array_of.push_back(array);
    }
    return shape;
}

/// Arguments per set: every element of every distinct array, then the Real parameters.
int arguments_per_set(const Builtin& builtin, const CallShape& shape) {
    int count = 0;
    for (const int length : shape.lengths) {
        count += length;
    }
    for (const ParamSpec& param : builtin.params) {
        count += param.kind == ArgKind::Array ? 0 : 1;
    }
    return count;
}

/// Outputs besides the value: the elements of the arrays the function writes into.
int written_elements(const CallShape& shape) {
    int count = 0;
    for (std::size_t i = 0; i < shape.lengths.size(); ++i) {
        count += shape.written[i] ? shape.lengths[i] : 0;
    }
    return count;
}

/// The model of one shape: argument set x[1] (0-based) of `sets`, output x[2].
std::string shape_model(const Builtin& builtin, const CallShape& shape, int sets) {
    const int per_set = arguments_per_set(builtin, shape);
    std::ostringstream out;
    out << "m(x[3], a[" << per_set * sets << "]) {\n";
    if (!shape.lengths.empty()) {
        out << "  array ";
        for (std::size_t i = 0; i < shape.lengths.size(); ++i) {
            out << (i == 0 ? "" : ", ") << "q" << i << "[" << shape.lengths[i] << "]";
        }
        out << ";\n";
    }
    out << "  base = x[1] * " << per_set << ";\n";
    int next = 1;
    for (std::size_t i = 0; i < shape.lengths.size(); ++i) {
        for (int e = 1; e <= shape.lengths[i]; ++e) {
            out << "  q" << i << "[" << e << "] = a[base + " << next++ << "];\n";
        }
    }
    out << "  val = " << builtin.display_name << "(";
    for (std::size_t k = 0; k < builtin.params.size(); ++k) {
        out << (k == 0 ? "" : ", ");
        if (shape.array_of[k] >= 0) {
            out << "q" << shape.array_of[k];
        } else {
            out << "a[base + " << next++ << "]";
        }
    }
    out << ");\n  res = val;\n";
    int offset = 0;
    for (std::size_t i = 0; i < shape.lengths.size(); ++i) {
        if (!shape.written[i]) {
            continue;
        }
        out << "  if x[2] > " << offset << ".5 then\n    if x[2] < " << offset + shape.lengths[i]
            << ".5 then\n      res = q" << i << "[x[2] - " << offset
            << "];\n    endif;\n  endif;\n";
        offset += shape.lengths[i];
    }
    out << "  m = res;\n}\n";
    return out.str();
}

/// One argument: degenerate values (0, small integers and indices, huge and tiny ones, a value
/// seen before) besides plain ones in [-2, 2]; always a float, so both sides read the same.
float argument(Random& random, const std::vector<float>& set) {
    const double kind = random.unit();
    double value = 0.0;
    if (kind < 0.1) {
        value = 0.0;
    } else if (kind < 0.25) {
        value = random.below(7) - 3;
    } else if (kind < 0.35) {
        value = 1 + random.below(4);
    } else if (kind < 0.4) {
        value = (random.chance(0.5) ? -1 : 1) * (1e3 + 9e3 * random.unit());
    } else if (kind < 0.45) {
        value = (random.chance(0.5) ? -1 : 1) * 1e-6 * (1 + 99 * random.unit());
    } else if (kind < 0.55 && !set.empty()) {
        value = set[static_cast<std::size_t>(random.below(static_cast<int>(set.size())))];
    } else {
        value = -2.0 + 4.0 * random.unit();
    }
    return static_cast<float>(value);
}

/// One argument set: arrays of triples repeat an earlier triple (equal points) now and then.
std::vector<float> argument_set(const Builtin& builtin, const CallShape& shape, Random& random) {
    std::vector<float> set;
    for (const int length : shape.lengths) {
        for (int e = 0; e < length; ++e) {
            if (e % 3 == 0 && e + 3 <= length && set.size() >= 3 && random.chance(0.15)) {
                const std::size_t from =
                    static_cast<std::size_t>(random.below(static_cast<int>(set.size() - 2)));
                for (int j = 0; j < 3; ++j) {
                    set.push_back(set[from + static_cast<std::size_t>(j)]);
                }
                e += 2;
                continue;
            }
            set.push_back(argument(random, set));
        }
    }
    for (const ParamSpec& param : builtin.params) {
        if (param.kind != ArgKind::Array) {
            set.push_back(argument(random, set));
        }
    }
    return set;
}

/// `params` with every non-integer moved by a random relative 2^-20 either way.
std::vector<double> perturbed(const std::vector<double>& params, Random& random) {
    std::vector<double> out = params;
    for (double& value : out) {
        if (value != std::floor(value)) {
            value *= 1.0 + k_perturbation * (2.0 * random.unit() - 1.0);
        }
    }
    return out;
}

/// Whether a float GPU value agrees with the CPU's, given the CPU's spread (infinite when the
/// perturbations change whether it fails or is infinite).
bool agrees(double gpu, double cpu, double spread, double largest) {
    if (std::isnan(cpu) && std::isnan(gpu)) {
        return true;
    }
    if (!std::isfinite(gpu) && std::isfinite(cpu) && largest >= k_huge) {
        return true; // an intermediate beyond float range
    }
    if (std::isnan(gpu) || std::isnan(cpu)) {
        return std::isinf(spread);
    }
    if (std::isinf(gpu) && (std::isinf(cpu) || std::abs(cpu) > FLT_MAX)) {
        return (gpu > 0) == (cpu > 0) || std::isinf(spread);
    }
    if (std::isinf(gpu) || std::isinf(cpu)) {
        return std::isinf(spread);
    }
    const double relative = k_relative * std::max(1.0, largest / 100.0);
    const double square_rounding = k_square_steps * FLT_EPSILON * largest * largest;
    return std::abs(gpu - cpu) <=
           relative * std::max(1.0, std::abs(cpu)) + k_spread_factor * spread + square_rounding;
}

/// max(1, the largest |argument| of a set).
double largest_argument(std::span<const float> set) {
    double largest = 1.0;
    for (const float value : set) {
        largest = std::max(largest, static_cast<double>(std::abs(value)));
    }
    return largest;
}

double spread_of(double value, std::span<const double> others) {
    double spread = 0.0;
    for (const double other : others) {
        if (std::isnan(other) != std::isnan(value) || std::isinf(other) != std::isinf(value)) {
            return INFINITY;
        }
        if (!std::isnan(value) && !std::isinf(value)) {
            spread = std::max(spread, std::abs(other - value));
        }
    }
    return spread;
}

class LibraryAgreement : public testing::TestWithParam<const Builtin*> {};

TEST_P(LibraryAgreement, gpu_matches_cpu) {
    const Builtin& builtin = *GetParam();
    const std::uint32_t seed = k_seed ^ name_hash(builtin.name);
    Random random(seed);
    std::string error;
    const std::unique_ptr<host::GlContext> context = create_context(Backend::Egl, error);
    ASSERT_NE(context, nullptr) << error;

    int compared = 0;
    int mismatches = 0;
    std::string report;
    for (int shape_index = 0; shape_index < k_shapes; ++shape_index) {
        const CallShape shape = call_shape(builtin, shape_index, random);
        const int per_set = arguments_per_set(builtin, shape);
        const int sets_per_draw = std::max(1, k_params_per_draw / std::max(1, per_set));
        const int outputs = 1 + written_elements(shape);
        const std::string text = shape_model(builtin, shape, sets_per_draw);
        CompileOptions options;
        options.validate_glsl = false;
        const CompileResult model = compile(SourceFile{"shape.hf", text}, options);
        ASSERT_TRUE(model.ok) << format_diagnostics(SourceFile{"shape.hf", text}, model.diagnostics)
                              << text;
        std::optional<host::FieldProbe> probe =
            host::FieldProbe::create(context->gl(), model.glsl, error);
        ASSERT_TRUE(probe) << error;

        for (int first = 0; first < k_sets_per_shape; first += sets_per_draw) {
            const int sets = std::min(sets_per_draw, k_sets_per_shape - first);
            std::vector<float> params;
            std::vector<glm::vec3> points;
            for (int s = 0; s < sets; ++s) {
                const std::vector<float> set = argument_set(builtin, shape, random);
                params.insert(params.end(), set.begin(), set.end());
                for (int o = 0; o < outputs; ++o) {
                    points.emplace_back(static_cast<float>(s), static_cast<float>(o), 0.0f);
                }
            }
            params.resize(static_cast<std::size_t>(per_set * sets_per_draw), 0.0f);
            const std::optional<std::vector<float>> gpu = probe->evaluate(points, params, error);
            ASSERT_TRUE(gpu) << error;
            const std::vector<double> exact(params.begin(), params.end());
            Evaluator cpu(model.program, exact);
            std::vector<std::unique_ptr<Evaluator>> moved;
            for (int k = 0; k < k_perturbations; ++k) {
                moved.push_back(
                    std::make_unique<Evaluator>(model.program, perturbed(exact, random)));
            }
            for (std::size_t i = 0; i < points.size(); ++i) {
                const glm::dvec3 p(points[i]);
                const double value = cpu.value(p);
                std::vector<double> others;
                for (const std::unique_ptr<Evaluator>& evaluator : moved) {
                    others.push_back(evaluator->value(p));
                }
                const double spread = spread_of(value, others);
                ++compared;
                const int s = static_cast<int>(points[i].x);
                const std::span<const float> set(params.data() + s * per_set,
                                                 static_cast<std::size_t>(per_set));
                if (agrees((*gpu)[i], value, spread, largest_argument(set))) {
                    continue;
                }
                if (++mismatches > k_reported) {
                    continue;
                }
                std::ostringstream line;
                line.precision(9);
                line << "shape " << shape_index << " set " << first + s << " output " << points[i].y
                     << ": gpu " << (*gpu)[i] << ", cpu " << value << ", cpu spread " << spread
                     << "; arguments";
                for (const float argument_value : set) {
                    line << " " << argument_value;
                }
                report += line.str() + "\n";
                if (mismatches == 1) {
                    report += "model:\n" + text;
                }
            }
        }
    }
    std::printf("%s: %d outputs compared, %d mismatches (seed %u)\n",
                std::string(builtin.display_name).c_str(), compared, mismatches, seed);
    EXPECT_EQ(mismatches, 0) << builtin.display_name << " (seed " << seed << "):\n" << report;
}

std::vector<const Builtin*> all_rows() {
    std::vector<const Builtin*> rows;
    for (const Builtin& builtin : builtins()) {
        rows.push_back(&builtin);
    }
    return rows;
}

std::string row_name(const testing::TestParamInfo<const Builtin*>& row) {
    return std::string(row.param->name);
}

INSTANTIATE_TEST_SUITE_P(Rows, LibraryAgreement, testing::ValuesIn(all_rows()), row_name);

} // namespace
} // namespace hf::test
