#pragma once
// The one front door of the headless renderer: a compiled model and options in, a picture out,
// from the GPU (EGL or OSMesa context + GpuRenderer) or from the CPU reference.

#include <memory>
#include <optional>
#include <string>

#include "hf2glsl/compile.hpp"
#include "host/context/gl_context.hpp"
#include "host/render/gpu_renderer.hpp"
#include "host/render/image.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Largest image width or height any back end renders (pixels), whatever the GL allows.
inline constexpr int k_max_image_size = 16384;

/// Checks the image size of `options` against 1 .. k_max_image_size. Returns false and sets
/// `error` to a plain sentence when it is out of range.
bool check_image_size(const RenderOptions& options, std::string& error);

/// A headless GL context and a GpuRenderer made in it, with what making them took.
struct GpuSession {
    std::unique_ptr<host::GlContext> context;
    /// Declared after the context, so that its GL objects go first.
    std::optional<GpuRenderer> renderer;
    double context_ms = 0;
    double shaders_ms = 0;

    /// The GL the renderer runs on, as RenderResult::gl has it.
    GlUsed gl_used() const;
};

/// Makes the context of `gl` (EGL surfaceless or OSMesa) and a GpuRenderer for `model` in it.
/// Returns nullopt and sets `error` to a plain sentence when no context can be made ("no GL
/// context available: ...") or a shader does not compile.
std::optional<GpuSession> open_gpu_session(const CompileResult& model, const GlChoice& gl,
                                           std::string& error);

/// As above, with the renderer options.evaluation asks for (GpuRenderer::create_for; a tape
/// renderer is lowered with options.params).
std::optional<GpuSession> open_gpu_session(const CompileResult& model, const GlChoice& gl,
                                           const RenderOptions& options, std::string& error);

/// Renders `model` (a successful compile) with `options`: Backend::Gpu makes a headless context
/// of `gl` (EGL surfaceless or OSMesa) and draws with a GpuRenderer; Backend::Cpu calls
/// render_cpu (one thread per core; `gl` is ignored). Returns nullopt and sets `error` to a
/// plain sentence when the size is out of range, no GL context can be made ("no GL context
/// available: ..."), a shader does not compile or GL reports an error. On the GPU the pass
/// timings start with "context" (making the context) and "shaders" (compiling the programs),
/// and the result names the GL it ran on.
std::optional<RenderResult> render_model(const CompileResult& model, const RenderOptions& options,
                                         Backend backend, const GlChoice& gl, std::string& error);

} // namespace hf::render
