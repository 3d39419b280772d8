#pragma once
// The one table of HyperFun built-ins: every operator-like function (sqrt, max, ...) and every
// library function of LIBRARY.md is one row. The checker reads the argument kinds and lengths,
// the CPU evaluator calls `cpu`, the GLSL emitter pulls `glsl_file` from glsl/library/.

#include <cstdint>
#include <span>
#include <string_view>

#include "hf2glsl/interval.hpp"
#include "hf2glsl/runtime.hpp"

namespace hf {

/// What an argument of a built-in must be: any real expression, or a bare array name.
enum class ArgKind : std::uint8_t { Real, Array };

/// Length rule for an array argument. The array must hold `per_n * N + extra` elements, where N
/// is the function's element count; `per_n == 0` means exactly `extra` elements (or any number
/// when `any`). The argument with `defines_n` fixes N: N = (length - extra) / per_n, which must be
/// a whole number >= 1. With `at_least`, longer arrays are accepted (the function reads only the
/// first elements).
struct ArrayLength {
    int per_n = 0;
    int extra = 0;
    bool defines_n = false;
    bool at_least = false;
    bool any = false;
};

/// One parameter of a built-in.
struct ParamSpec {
    ArgKind kind = ArgKind::Real;
    ArrayLength length{};
    /// The function writes into this array (space transformations, hfConvArc's bookkeeping).
    bool mutated = false;
};

/// Which section of LIBRARY.md a row comes from.
enum class BuiltinGroup : std::uint8_t {
    Builtin,        ///< section 1: sqrt, exp, ..., max, min, mod, atan2, ...
    Primitive,      ///< section 2
    Convolution,    ///< section 3
    Transformation, ///< section 4
    Blend,          ///< section 5
    Distance,       ///< section 6: distance primitives and SARDEF operations
    Attribute,      ///< section 7: attributes in `s`; see `cpu` below
};

/// CPU implementation. `args` follow the HyperFun argument order; array arguments point at the
/// caller's storage (mutating functions write through `data`). Run-time errors go to `status`.
using CpuImpl = double (*)(std::span<const ArgValue> args, EvalStatus& status);

/// Interval form on the CPU (docs/interval.md): bounds of the value over every combination of
/// argument values within the argument intervals (arrays: every element within its interval).
/// `status.fail` when every combination fails, `status.give_up` when nothing is known. Arrays the
/// function writes into receive intervals that hold every value the point form writes.
using IntervalImpl = Interval (*)(std::span<const IntervalArg> args, IntervalStatus& status);

/// One built-in function.
struct Builtin {
    /// Lower-case name as the scanner produces it ("hfsphere").
    std::string_view name;
    /// Spelling used in messages and docs ("hfSphere").
    std::string_view display_name;
    BuiltinGroup group;
    std::span<const ParamSpec> params;
    /// Value on the CPU (attribute functions: the reference's value and arrays, with the
    /// decisions of docs/semantics-attributes.md).
    CpuImpl cpu;
    /// GLSL function name; for functions with array parameters the emitted name gets the suffix
    /// described in glsl/library/README.md (one instantiation per array-length signature).
    std::string_view glsl_name;
    /// File in glsl/library/ (without directory) that defines `glsl_name`.
    std::string_view glsl_file;
    /// Comma-separated helper files of glsl/library/ that `glsl_file` needs ("" when none).
    std::string_view glsl_requires;
    /// Interval form on the CPU; nullptr: a call gives up (the whole interval is unknown).
    IntervalImpl interval = nullptr;
    /// File in glsl/library/ that defines the interval form `glsl_name` + "_iv" (a template as
    /// `glsl_file`, with vec2 intervals for reals and array elements); "": a call gives up.
    std::string_view glsl_interval_file{};
    /// Comma-separated helper files that `glsl_interval_file` needs.
    std::string_view glsl_interval_requires{};
};

/// Every built-in, in LIBRARY.md order.
std::span<const Builtin> builtins();

/// The row named `lowercase_name`, or nullptr.
const Builtin* find_builtin(std::string_view lowercase_name);

} // namespace hf
