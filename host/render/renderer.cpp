#include "host/render/renderer.hpp"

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

GlUsed GpuSession::gl_used() const {
    return {context->backend(), context->gl_string(GL_VENDOR), context->gl_string(GL_RENDERER),
            context->gl_string(GL_VERSION), context->software_fallback()};
}

std::optional<GpuSession> open_gpu_session(const CompileResult& model, const GlChoice& gl,
                                           std::string& error) {
    return open_gpu_session(model, gl, RenderOptions{}, error);
}

std::optional<GpuSession> open_gpu_session(const CompileResult& model, const GlChoice& gl,
                                           const RenderOptions& options, std::string& error) {
    GpuSession session;
    Clock::time_point start = Clock::now();
    session.context = gl.api == GlApi::Egl
                          ? host::create_egl_surfaceless_context(error, {gl.egl_device})
                          : host::create_osmesa_context(error);
    if (!session.context) {
        return std::nullopt;
    }
    session.context_ms = milliseconds_since(start);
    start = Clock::now();
    session.renderer = GpuRenderer::create_for(session.context->gl(), model, options, error);
    if (!session.renderer) {
        return std::nullopt;
    }
    session.shaders_ms = milliseconds_since(start);
    return session;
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
    std::optional<GpuSession> session = open_gpu_session(model, gl, options, error);
    if (!session) {
        return std::nullopt;
    }
    std::optional<RenderResult> result = session->renderer->render(options, error);
    if (result) {
        std::vector<std::pair<std::string, double>>& pass_ms = result->stats.pass_ms;
        pass_ms.insert(pass_ms.begin(),
                       {{"context", session->context_ms}, {"shaders", session->shaders_ms}});
        result->gl = session->gl_used();
    }
    return result;
}

} // namespace hf::render
