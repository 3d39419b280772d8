#pragma once
// The paper's marching against the dense reference: the smallest Lipschitz value of the list
// whose hit mask agrees with it.

#include "hf2glsl/compile.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/tool/bench/bench_rows.hpp"
#include "host/tool/bench_command.hpp"

namespace hf::tool::bench {

/// At the search size: times the dense reference and counts its evaluations and those of the
/// default marching, then renders the paper's marching at each value of --lipschitz in turn
/// (on the CPU reference where llvmpipe cuts rays short) until its hit mask agrees with the
/// dense one on --agreement of the pixels (row.paper_lipschitz) or a try takes longer than
/// --time-cap (row.search_capped). Each try goes to row.tries and a line to standard error.
/// Throws BenchFailure when a render fails.
void search_lipschitz(const BenchArguments& arguments, render::GpuRenderer& renderer,
                      const CompileResult& model, ModelRow& row);

} // namespace hf::tool::bench
