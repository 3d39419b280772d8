#include "host/render/backend_choice.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <memory>

#include "host/context/egl_context.hpp"
#include "host/context/osmesa_context.hpp"

namespace hf::render {

namespace {

std::string lower_case(std::string_view text) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower;
}

std::string kilobytes(std::size_t bytes) { return std::to_string((bytes + 512) / 1024) + " KiB"; }

} // namespace

bool is_software_renderer(std::string_view gl_renderer) {
    const std::string renderer = lower_case(gl_renderer);
    constexpr std::array<std::string_view, 4> k_names = {"llvmpipe", "softpipe", "swrast",
                                                         "swiftshader"};
    return std::any_of(k_names.begin(), k_names.end(), [&](std::string_view name) {
        return renderer.find(name) != std::string::npos;
    });
}

BackendChoice choose_backend(std::size_t glsl_bytes, std::string_view gl_renderer) {
    if (glsl_bytes <= k_software_glsl_limit) {
        return {Backend::Gpu, "the gpu: the model's GLSL is " + kilobytes(glsl_bytes)};
    }
    if (!is_software_renderer(gl_renderer)) {
        return {Backend::Gpu, "the gpu: " + std::string(gl_renderer) +
                                  " is not a software "
                                  "rasteriser"};
    }
    return {Backend::Cpu, "the cpu: the model's GLSL is " + kilobytes(glsl_bytes) + ", which " +
                              std::string(gl_renderer) +
                              " would take minutes to compile (--backend gpu to insist)"};
}

BackendChoice choose_backend(const CompileResult& model, const GlChoice& gl) {
    if (model.glsl.size() <= k_software_glsl_limit) {
        return choose_backend(model.glsl.size(), "");
    }
    std::string error;
    const std::unique_ptr<host::GlContext> context =
        gl.api == GlApi::Egl ? host::create_egl_surfaceless_context(error, {gl.egl_device})
                             : host::create_osmesa_context(error);
    if (!context) {
        return {Backend::Gpu, "the gpu: no GL context to ask (" + error + ")", true};
    }
    BackendChoice choice = choose_backend(model.glsl.size(), context->gl_string(GL_RENDERER));
    choice.probed = true;
    return choice;
}

} // namespace hf::render
