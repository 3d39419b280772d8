#pragma once
// One render of a benchmark case: the options `hfsketch render` would use, and a GPU render
// that throws on failure.

#include <string>

#include "hf2glsl/compile.hpp"
#include "host/render/gpu_renderer.hpp"

namespace hf::tool::bench {

/// The render options `hfsketch render MODEL --style STYLE --size SIZE` would use. Throws
/// UsageError for a bad style or size.
render::RenderOptions command_options(const CompileResult& model, const std::string& style,
                                      const std::string& size);

/// `renderer`'s render with `options`; throws BenchFailure with the renderer's error.
render::RenderResult gpu_render(render::GpuRenderer& renderer,
                                const render::RenderOptions& options);

} // namespace hf::tool::bench
