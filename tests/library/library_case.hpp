#pragma once
// Table-driven tests of the CPU library: one LibraryCase per line, run through the built-in
// table (find_builtin), so the rows' argument lists are exercised too.

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"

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

} // namespace hf::testing
