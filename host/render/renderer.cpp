#include "host/render/renderer.hpp"

#include <memory>

#include "host/context/egl_context.hpp"
#include "host/context/osmesa_context.hpp"
#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/render/stopwatch.hpp"

namespace hf::render {

bool check_image_size(const RenderOptions& options, std::string& error) {
    const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
    if (options.width < 1 || options.height < 1) {
        error = "the image size " + size + " is too small: width and height must be at least 1";
        return false;
    }
    if (options.width > k_max_image_size || options.height > k_max_image_size) {
        error = "the image size " + size + " is too large: at most " +
                std::to_string(k_max_image_size) + " pixels per side";
        return false;
    }
    return true;
}

std::optional<RenderResult> render_model(const CompileResult& model, const RenderOptions& options,
                                         Backend backend, const GlChoice& gl, std::string& error) {
    if (!model.ok) {
        error = "the model did not compile";
        return std::nullopt;
    }
    if (!check_image_size(options, error)) {
        return std::nullopt;
    }
    if (backend == Backend::Cpu) {
        return render_cpu(model, options);
    }
    Clock::time_point start = Clock::now();
    std::unique_ptr<host::GlContext> context =
        gl.api == GlApi::Egl ? host::create_egl_surfaceless_context(error, {gl.egl_device})
                             : host::create_osmesa_context(error);
    if (!context) {
        return std::nullopt;
    }
    const double context_ms = milliseconds_since(start);
    start = Clock::now();
    // The renderer's GL objects go before the context that owns them.
    std::optional<GpuRenderer> renderer = GpuRenderer::create(context->gl(), model, error);
    if (!renderer) {
        return std::nullopt;
    }
    const double shaders_ms = milliseconds_since(start);
    std::optional<RenderResult> result = renderer->render(options, error);
    if (result) {
        std::vector<std::pair<std::string, double>>& pass_ms = result->stats.pass_ms;
        pass_ms.insert(pass_ms.begin(), {{"context", context_ms}, {"shaders", shaders_ms}});
        result->gl = {context->backend(), context->gl_string(GL_VENDOR),
                      context->gl_string(GL_RENDERER), context->gl_string(GL_VERSION),
                      context->software_fallback()};
    }
    return result;
}

} // namespace hf::render
