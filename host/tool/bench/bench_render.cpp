#include "host/tool/bench/bench_render.hpp"

#include <optional>

#include "host/tool/bench/bench_rows.hpp"
#include "host/tool/render_options_cli.hpp"

namespace hf::tool::bench {

render::RenderOptions command_options(const CompileResult& model, const std::string& style,
                                      const std::string& size) {
    RenderOptionArguments arguments;
    arguments.style = style;
    arguments.size = size;
    return make_render_options(arguments, model.info);
}

render::RenderResult gpu_render(render::GpuRenderer& renderer,
                                const render::RenderOptions& options) {
    std::string error;
    std::optional<render::RenderResult> result = renderer.render(options, error);
    if (!result) {
        throw BenchFailure{error};
    }
    return std::move(*result);
}

} // namespace hf::tool::bench
