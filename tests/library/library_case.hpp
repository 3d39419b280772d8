#pragma once
// Table-driven tests of the CPU library: one LibraryCase per line, run through the built-in
// table (find_builtin), so the rows' argument lists are exercised too.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/interval.hpp"

namespace hf::testing {

/// One argument: a real, or an array (copied, so a call can write into it).
struct TestArg {
    bool is_array = false;
    double real = 0.0;
    std::vector<double> array;
};

inline TestArg real(double v) { return {false, v, {}}; }
inline TestArg array(std::vector<double> values) { return {true, 0.0, std::move(values)}; }

/// One call and what it must give. `error` non-empty: the call must fail with exactly that
/// message. `first_array_after` non-empty: the first argument must hold these values afterwards
/// (space transformations).
struct LibraryCase {
    std::string function;
    std::vector<TestArg> args;
    double expected = 0.0;
    double tolerance = 0.0;
    std::string error;
    std::vector<double> first_array_after;
};

/// A case that must succeed with `expected` (within `tolerance`).
inline LibraryCase value_case(std::string function, std::vector<TestArg> args, double expected,
                              double tolerance = 1e-12) {
    return {std::move(function), std::move(args), expected, tolerance, "", {}};
}

/// A case that must fail with `error`.
inline LibraryCase error_case(std::string function, std::vector<TestArg> args, std::string error) {
    return {std::move(function), std::move(args), 0.0, 0.0, std::move(error), {}};
}

/// A transformation case: returns 1 and leaves `after` in its first argument.
inline LibraryCase mapping_case(std::string function, std::vector<TestArg> args,
                                std::vector<double> after, double tolerance = 1e-12) {
    return {std::move(function), std::move(args), 1.0, tolerance, "", std::move(after)};
}

inline void PrintTo(const LibraryCase& c, std::ostream* out) {
    *out << c.function << "(";
    for (std::size_t i = 0; i < c.args.size(); ++i) {
        *out << (i > 0 ? ", " : "");
        if (c.args[i].is_array) {
            *out << "[";
            for (std::size_t j = 0; j < c.args[i].array.size(); ++j) {
                *out << (j > 0 ? ", " : "") << c.args[i].array[j];
            }
            *out << "]";
        } else {
            *out << c.args[i].real;
        }
    }
    *out << ")";
}

/// Test name for gtest: function name and position in the table.
inline std::string case_name(const ::testing::TestParamInfo<LibraryCase>& info) {
    return info.param.function + "_" + std::to_string(info.index);
}

/// Calls the case's function through the table and checks the outcome.
inline void check_case(const LibraryCase& c) {
    const Builtin* builtin = find_builtin(c.function);
    ASSERT_NE(builtin, nullptr) << "no built-in named " << c.function;
    ASSERT_EQ(builtin->params.size(), c.args.size()) << "arity of " << c.function;
    std::vector<TestArg> args = c.args;
    std::vector<ArgValue> values;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const bool wants_array = builtin->params[i].kind == ArgKind::Array;
        ASSERT_EQ(wants_array, args[i].is_array) << "kind of argument " << i + 1;
        values.push_back(args[i].is_array ? ArgValue{0.0, args[i].array.data(),
                                                     static_cast<int>(args[i].array.size())}
                                          : ArgValue{args[i].real, nullptr, 0});
    }
    EvalStatus status;
    const double value = builtin->cpu(values, status);
    if (!c.error.empty()) {
        ASSERT_TRUE(status.failed()) << "expected the error \"" << c.error << "\", got " << value;
        EXPECT_EQ(std::string(status.error), c.error);
        return;
    }
    ASSERT_FALSE(status.failed()) << "unexpected error: " << status.error;
    EXPECT_NEAR(value, c.expected, c.tolerance);
    if (!c.first_array_after.empty()) {
        ASSERT_EQ(args[0].array.size(), c.first_array_after.size());
        for (std::size_t i = 0; i < c.first_array_after.size(); ++i) {
            EXPECT_NEAR(args[0].array[i], c.first_array_after[i], c.tolerance)
                << "element " << i + 1 << " of the first argument";
        }
    }
}

/// Deterministic numbers in [0, 1) (splitmix64), for the interval checks.
class CaseHash {
  public:
    explicit CaseHash(std::uint64_t seed) : state_(seed) {}
    double next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        return static_cast<double>(z >> 11) * 0x1p-53;
    }

  private:
    std::uint64_t state_;
};

/// The interval form of the case's function (docs/interval.md) around the case's arguments: the
/// first array argument's elements (the point of a primitive or transformation) and, with
/// `all_reals`, every real argument, each given the interval [v - width, v + width]. Every
/// value of the point form at 24 random argument combinations inside the intervals (and every
/// element it writes into its first array) must lie within the interval form's (its first
/// array's); where the form says that every combination fails, each must fail. With width 0
/// the interval must be tight: within 1e-9 (1 + |value|) of the point value. A function without
/// interval form, or a form that gives up, passes.
inline void check_interval_case(const LibraryCase& c, double width, bool all_reals) {
    const Builtin* builtin = find_builtin(c.function);
    ASSERT_NE(builtin, nullptr);
    if (builtin->interval == nullptr) {
        return;
    }
    int first_array = -1;
    for (std::size_t i = 0; i < c.args.size(); ++i) {
        if (c.args[i].is_array && first_array < 0) {
            first_array = static_cast<int>(i);
        }
    }
    // Interval arguments.
    std::vector<std::vector<Interval>> interval_arrays(c.args.size());
    std::vector<IntervalArg> interval_args(c.args.size());
    for (std::size_t i = 0; i < c.args.size(); ++i) {
        const TestArg& arg = c.args[i];
        const bool widened = static_cast<int>(i) == first_array || (!arg.is_array && all_reals);
        const double w = widened ? width : 0.0;
        if (arg.is_array) {
            for (const double v : arg.array) {
                interval_arrays[i].push_back({v - w, v + w});
            }
            interval_args[i].data = interval_arrays[i].data();
            interval_args[i].length = static_cast<int>(arg.array.size());
        } else {
            interval_args[i].real = {arg.real - w, arg.real + w};
        }
    }
    IntervalStatus status;
    const Interval bounds = builtin->interval(interval_args, status);
    if (status.gave_up) {
        return;
    }
    ASSERT_FALSE(std::isnan(bounds.lo) || std::isnan(bounds.hi));
    ASSERT_LE(bounds.lo, bounds.hi);
    CaseHash hash(0x5eed + static_cast<std::uint64_t>(width * 1e6) + (all_reals ? 7 : 0));
    std::ostringstream report;
    int violations = 0;
    for (int sample = 0; sample < 24; ++sample) {
        std::vector<TestArg> args = c.args;
        std::vector<ArgValue> values;
        for (std::size_t i = 0; i < args.size(); ++i) {
            TestArg& arg = args[i];
            const bool widened = static_cast<int>(i) == first_array || (!arg.is_array && all_reals);
            // Sample 0 is the middle; the others random (each end half the time for reals).
            auto pick = [&](double v) {
                if (!widened || width == 0.0 || sample == 0) {
                    return v;
                }
                return v - width + 2.0 * width * hash.next();
            };
            if (arg.is_array) {
                for (double& v : arg.array) {
                    v = pick(v);
                }
                values.push_back({0.0, arg.array.data(), static_cast<int>(arg.array.size())});
            } else {
                arg.real = pick(arg.real);
                values.push_back({arg.real, nullptr, 0});
            }
        }
        EvalStatus point_status;
        const double value = builtin->cpu(values, point_status);
        if (status.all_failed) {
            if (!point_status.failed() && ++violations <= 3) {
                report << "the interval form says every point fails, but one gives " << value
                       << "\n";
            }
            continue;
        }
        if (point_status.failed() || std::isnan(value)) {
            continue;
        }
        if (!(bounds.lo <= value && value <= bounds.hi) && ++violations <= 3) {
            report << "[" << bounds.lo << ", " << bounds.hi << "] misses " << value << "\n";
        }
        if (width == 0.0 && bounds.hi - bounds.lo > 1e-9 * (1.0 + std::abs(value)) &&
            !(bounds.lo == value && bounds.hi == value) && ++violations <= 3) {
            report << "point arguments: [" << bounds.lo << ", " << bounds.hi
                   << "] is loose around " << value << "\n";
        }
        if (first_array >= 0 && builtin->params[static_cast<std::size_t>(first_array)].mutated) {
            const std::vector<double>& out = args[static_cast<std::size_t>(first_array)].array;
            const std::vector<Interval>& out_bounds =
                interval_arrays[static_cast<std::size_t>(first_array)];
            for (std::size_t k = 0; k < out.size(); ++k) {
                if (!(out_bounds[k].lo <= out[k] && out[k] <= out_bounds[k].hi) &&
                    ++violations <= 3) {
                    report << "element " << k + 1 << ": [" << out_bounds[k].lo << ", "
                           << out_bounds[k].hi << "] misses " << out[k] << "\n";
                }
            }
        }
    }
    EXPECT_EQ(violations, 0) << "width " << width << (all_reals ? ", all reals" : "") << ":\n"
                             << report.str();
}

/// check_interval_case for the widths 0, 1e-3, 0.05 and 0.5, around the point only and around
/// every real too.
inline void check_interval_forms(const LibraryCase& c) {
    for (const double width : {0.0, 1e-3, 0.05, 0.5}) {
        for (const bool all_reals : {false, true}) {
            check_interval_case(c, width, all_reals);
        }
    }
}

} // namespace hf::testing
