#pragma once
// Running and timing the cases of `hfsketch bench`: a model, and the model in one style.

#include <string>

#include "hf2glsl/compile.hpp"
#include "host/gl/gl_functions.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/tool/bench/bench_rows.hpp"
#include "host/tool/bench_command.hpp"

namespace hf::tool::bench {

/// Compiles the model at `path`, links its programs on `gl` (the compile time: link + first
/// frame - a later frame), runs the Lipschitz search, then every style of --styles. Progress
/// goes to standard error. Throws BenchFailure when the model does not compile or a render or
/// command fails, UsageError for a bad style or size.
ModelRow run_model(const BenchArguments& arguments, const host::GlFunctions& gl,
                   const std::string& path);

/// The model in one style: --runs timed GPU frames after --warmup, the paper's marching at L*
/// (measured, or scaled from the search size beyond --time-cap), the CPU reference at
/// --cpu-size (scaled by the pixel count) and the whole `hfsketch render` command with the
/// shader caches off and on. Throws as run_model.
StyleRow run_style(const BenchArguments& arguments, render::GpuRenderer& renderer,
                   const CompileResult& model, const std::string& style, const ModelRow& row);

} // namespace hf::tool::bench
