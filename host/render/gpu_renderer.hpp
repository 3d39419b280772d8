#pragma once
// The GPU renderer: docs/rendering.md in OpenGL 4.5 core shaders (glsl/render/), drawn into
// framebuffer objects of whatever context is current (EGL, OSMesa, a window). The context is
// made outside, so the headless command and the real-time viewer share this code.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/tape/gpu_tape.hpp"
#include "hf2glsl/tape/tape.hpp"
#include "host/gl/float_target.hpp"
#include "host/gl/gl_object.hpp"
#include "host/render/gpu_passes/programs.hpp"
#include "host/render/gpu_passes/targets.hpp"
#include "host/render/image.hpp"
#include "host/render/image_region.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// One model's shaders and the render targets, kept between frames. Belongs to the context
/// that was current at create(), which must be current whenever it is used or destroyed.
///
/// A frame is six passes: (a) tiles (interval marching): the bound of every 4 x 4 pixel tile
/// into a ceil(W/4) x ceil(H/4) RGBA32F target (depth, empty, interval evaluations); (b)
/// mega-pixels: one ray per n x n block centre into a ceil(W/n) x ceil(H/n) RGBA32F target
/// (styles dither8, dither4, random, strokes); (c) pixels: one ray per pixel into a W x H
/// RGBA32F target of two attachments (grey and class, steps, field and interval evaluations;
/// the surface texel: normal and t); (d) strokes: instanced quads, up to 3 per block, inked
/// with GL_MIN blending into an R32F target (style strokes), and for colour-pencil and brush the
/// same quads again in each stroke's colour, GL_MIN per channel into an RGBA32F target
/// (docs/rendering.md, "Colour styles"); (e) lines (--lines contour): the
/// line mask from the surface texels into an R32F target; (f) composite: the final grey into
/// an R32F target. Every target stores the image's top row first; the targets of (a), (b) and
/// (c) have two RGBA32F attachments each. Passes (a), (b) and (c) are one program
/// (glsl/render/trace.frag), in which every field evaluation goes through a single hf_model
/// call and a single hf_model_interval call, so a model is compiled once. Each pass is a file of
/// host/render/gpu_passes/ (passes.hpp), as the CPU reference's are of host/cpu_reference/;
/// this class owns the programs and targets and calls the passes in order.
class GpuRenderer {
  public:
    /// Compiles the programs for `model` (a successful compile) with the functions of the
    /// current context. Returns nullopt and sets `error` (with the driver's info log) when a
    /// shader does not compile or link; when the driver rejects lines made from the model,
    /// `error` starts with them as diagnostics at the model (file:line:col: error: ...).
    static std::optional<GpuRenderer> create(const host::GlFunctions& gl,
                                             const CompileResult& model, std::string& error);

    /// As create(), with the tape interpreter (glsl/tape/, docs/tape.md) in place of the
    /// model's GLSL and `tape` (the model lowered) in a buffer bound for every draw: no shader
    /// is made from the model. Also returns nullopt and sets `error` when the tape needs more
    /// registers than the interpreter has (the caller then keeps create()).
    static std::optional<GpuRenderer> create_from_tape(const host::GlFunctions& gl,
                                                       const CompileResult& model,
                                                       const tape::Tape& tape, std::string& error);

    /// The renderer `options.evaluation` asks for (docs/tape.md): Glsl, create(); Tape, the model
    /// lowered with options.params, on the interpreter with per-tile tapes (nullopt and `error`
    /// when the model has no tape or it does not fit the interpreter).
    static std::optional<GpuRenderer> create_for(const host::GlFunctions& gl,
                                                 const CompileResult& model,
                                                 const RenderOptions& options, std::string& error);

    /// What the renderer evaluates the field with: Glsl or Tape.
    Evaluation evaluation() const { return tape_ ? Evaluation::Tape : Evaluation::Glsl; }

    /// Draws one frame of `options` into the targets (resized when the image size or the
    /// style's block size changed), without reading anything back. Returns false and sets
    /// `error` when the size is out of range for this GL or GL reports an error.
    bool draw(const RenderOptions& options, std::string& error);

    /// render(options, whole_image(options), error).
    std::optional<RenderResult> render(const RenderOptions& options, std::string& error);

    /// Draws the window of `region` (render_window: the targets hold that part of the image
    /// only), then reads back what the whole picture has in `region`, as render_cpu does for a
    /// region (cpu_renderer.hpp): the picture, hit mask, line ink and hit t of its pixels
    /// (row 0 at the top), the strokes of the blocks it owns (computed on the host from the
    /// mega-pixel target with the shared stroke rules, as the shader draws them), the
    /// silhouette outline of its hit mask in image coordinates, and its counters (its pixels,
    /// the blocks and tiles it owns), with the time of every pass. Returns nullopt and sets
    /// `error` when `region` is empty or not inside the image, or as draw() does.
    std::optional<RenderResult> render(const RenderOptions& options, const ImageRegion& region,
                                       std::string& error);

    /// The dense reference's hits for every pixel of `options` (its marching and style are
    /// ignored): a silhouette render with --marching dense, whose rays cut short by llvmpipe's
    /// loop limit go on in resumed draws (RenderStats::pixel_draws). Returns nullopt with
    /// `error` when the render fails or a ray is still cut short at the end.
    std::optional<RenderResult> dense_hits(const RenderOptions& options, std::string& error);

    /// The picture of the last draw(): an R32F W x H texture of grey bytes 0..255, row 0 at the
    /// top; 0 before the first draw.
    GLuint image_texture() const { return targets_.image ? targets_.image->texture() : 0; }

    /// Whether pictures in `style` are in colour (RenderResult::colour): the model's object has
    /// s, or the style is a colour style.
    bool picture_in_colour(Style style) const {
        return programs_.model_has_colour || is_colour_style(style);
    }

    /// The colour picture of the last draw() when it was in colour: an RGBA32F W x H texture,
    /// channels 0..1, row 0 at the top; 0 otherwise.
    GLuint colour_texture() const { return targets_.colour ? targets_.colour->texture() : 0; }

    /// Largest image width and height this context can render: the smallest of
    /// GL_MAX_TEXTURE_SIZE, GL_MAX_VIEWPORT_DIMS and k_max_image_size (renderer.hpp).
    int max_image_size() const { return max_image_size_; }

  private:
    GpuRenderer(const host::GlFunctions& gl, gpu_passes::GpuPrograms programs);

    /// Draws `window` of the image of `options` (whole_image, or a render_window) into the
    /// targets, as draw() does: sets the uniforms, then draws the passes (gpu_passes/passes.hpp)
    /// in order.
    bool draw_window(const RenderOptions& options, const ImageRegion& window, std::string& error);

    const host::GlFunctions* gl_;
    gpu_passes::GpuPrograms programs_;
    /// trace.frag's RayProgress: rays of the last draw still cut short, and rays it got
    /// further.
    host::GlBuffer ray_progress_;
    /// Lowers the tape again when `options` has other parameters than the tape (a renderer of
    /// create_for; one of create_from_tape keeps its tape), and builds,
    /// uploads and binds the tapes of `window`'s tiles (tile_tapes.hpp; with interval or dense
    /// marching: the Lipschitz stepping reads the field's value). Returns false and sets
    /// `error` when the new parameters' tape cannot be made.
    bool prepare_tape(const RenderOptions& options, const ImageRegion& window, std::string& error);

    /// The tape's words, for a renderer made by create_from_tape (else empty).
    host::GlBuffer tape_buffer_;
    /// The per-tile tapes' table of the last window (glsl/tape/tape_tiles.glsl).
    host::GlBuffer tape_tiles_buffer_;
    /// The program the tape was lowered from, the tape and its parameters (a renderer on the
    /// tape).
    std::shared_ptr<const CheckedProgram> tape_program_;
    std::optional<tape::Tape> tape_;
    /// tape_ encoded for the interpreter (registers allocated), again only when it is lowered
    /// again.
    std::optional<tape::GpuTape> gpu_tape_;
    std::vector<double> tape_params_;
    /// The op groups the interpreter was compiled with (tape::InterpreterOptions::op_groups).
    std::uint32_t interpreter_op_groups_ = 0;
    /// Instructions the last window's tiles evaluate, summed over the tiles (RenderStats).
    std::size_t tile_tape_instructions_ = 0;
    long long tape_tiles_ = 0;
    int max_image_size_ = 0;
    /// The targets of the last window.
    gpu_passes::GpuTargets targets_;
    /// Draws of the pixel and of the mega-pixel pass in the last draw().
    int pixel_draws_ = 0;
    int megapixel_draws_ = 0;
    /// Timings of the last draw(), in pass order.
    std::vector<std::pair<std::string, double>> pass_ms_;
};

} // namespace hf::render
