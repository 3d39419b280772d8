#pragma once
// Which back end `hfsketch render --backend auto` (the default) draws with: the gpu, except
// where a software rasteriser would spend longer compiling the model's GLSL than the cpu
// takes for the whole picture (docs/rendering.md, "Back ends").

#include <cstddef>
#include <string>
#include <string_view>

#include "hf2glsl/compile.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Model GLSL longer than this goes to the cpu on a software rasteriser: llvmpipe compiles
/// about 10 KB a second of it (the tiger's 100 KB in 10 s, the corpus's 968 KB text model in
/// 83 s), the cpu draws that text model in under 2 s.
inline constexpr std::size_t k_software_glsl_limit = 256 * 1024;

/// Whether a GL_RENDERER string names a software rasteriser (Mesa's llvmpipe, softpipe,
/// swrast; SwiftShader).
bool is_software_renderer(std::string_view gl_renderer);

/// The back end and why, in a sentence for --verbose.
struct BackendChoice {
    Backend backend = Backend::Gpu;
    std::string reason;
    /// Whether a GL context was made to read its renderer.
    bool probed = false;
};

/// The choice for GLSL of `glsl_bytes` on a GL whose GL_RENDERER is `gl_renderer`.
BackendChoice choose_backend(std::size_t glsl_bytes, std::string_view gl_renderer);

/// The choice for `model` (compiled with its GLSL): the gpu without asking the GL where its GLSL
/// is within k_software_glsl_limit; else a context of `gl` is made to read its renderer (the gpu
/// where none can be made: its error is then the render's).
BackendChoice choose_backend(const CompileResult& model, const GlChoice& gl);

} // namespace hf::render
