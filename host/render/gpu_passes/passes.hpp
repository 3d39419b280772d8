#pragma once
// The passes of one GPU frame (docs/rendering.md, "The GPU renderer's passes"), one file each,
// called in this order by GpuRenderer::draw_window. Each pass decides from the options whether
// it runs, binds what it reads, draws and ends its timing.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "host/gl/float_target.hpp"
#include "host/render/gpu_passes/programs.hpp"
#include "host/render/gpu_passes/targets.hpp"
#include "host/render/image_region.hpp"
#include "host/render/render_options.hpp"
#include "host/render/stopwatch.hpp"

namespace hf::render::gpu_passes {

/// trace.frag's RayProgress (binding k_ray_progress_binding).
struct RayProgress {
    GLuint cut_short_rays = 0;
    GLuint advanced_rays = 0;
};
inline constexpr GLuint k_ray_progress_binding = 0;

/// The times of a frame's passes (RenderStats::pass_ms), in pass order.
class PassTimer {
  public:
    /// Times from now into `times`.
    PassTimer(const host::GlFunctions& gl, std::vector<std::pair<std::string, double>>& times)
        : gl_(gl), times_(times) {}

    /// Waits for the GPU (glFinish), so that each time is the pass's own, then adds the time
    /// since the last pass ended as `name`.
    void end_pass(const char* name) {
        gl_.glFinish();
        times_.emplace_back(name, milliseconds_since(start_));
        start_ = Clock::now();
    }

  private:
    const host::GlFunctions& gl_;
    std::vector<std::pair<std::string, double>>& times_;
    Clock::time_point start_ = Clock::now();
};

/// What every pass of one frame draws with.
struct Frame {
    const host::GlFunctions& gl;
    const GpuPrograms& programs;
    GpuTargets& targets;
    /// The options of the grey picture (grey_pass_options), which every pass but the colour
    /// passes draws, and those of the picture itself.
    const RenderOptions& options;
    const RenderOptions& picture_options;
    /// Whether the picture is in colour (GpuRenderer::picture_in_colour).
    bool in_colour;
    /// trace.frag's RayProgress buffer.
    GLuint ray_progress;
    PassTimer& timer;
};

/// Uploads the uniforms of `options` and of `window` (its top-left pixel is u_origin) to every
/// program but the colour passes' (pass_uniforms.cpp).
void set_uniforms(const host::GlFunctions& gl, const GpuPrograms& programs,
                  const RenderOptions& options, const ImageRegion& window);

/// The colour passes' uniforms for a picture of `options` (its own style, not the grey one).
void set_colour_uniforms(const host::GlFunctions& gl, const GpuPrograms& programs,
                         const RenderOptions& options, const ImageRegion& window);

/// Draws a fullscreen triangle with `program` into `target`.
inline void draw_fullscreen(const host::GlFunctions& gl, GLuint program,
                            const host::FloatTarget& target) {
    target.bind();
    gl.glUseProgram(program);
    gl.glDrawArrays(GL_TRIANGLES, 0, 3);
}

/// Draws trace.frag's pass `pass` (u_pass) into `target`, then continues the rays llvmpipe's
/// loop limit cut short in further draws while they get further (interval and dense marching),
/// from copies of the target's first attachment and of `state_attachment` (trace.frag's
/// u_resume_state) in the resume target, which the first of them makes; then ends the pass's
/// time as `name`. Returns the number of draws; nullopt with `error` when the resume target
/// cannot be made.
std::optional<int> draw_resumed(const Frame& frame, int pass, const host::FloatTarget& target,
                                int state_attachment, const char* name, std::string& error);

/// Draws up to k_max_block_strokes stroke quads per block (stroke.vert) with `program` into
/// `target`, blended with GL_MIN, reading the mega-pixel target on units 0 to 2.
void draw_strokes(const Frame& frame, GLuint program, const host::FloatTarget& target);

/// (a) Tiles (interval marching): the bound of every k_tile_size tile.
void draw_tiles(const Frame& frame);

/// (b) Mega-pixels (styles with blocks), starting from the tiles' bounds. Returns its draws (0
/// when the style has none), nullopt with `error` as draw_resumed.
std::optional<int> draw_megapixels(const Frame& frame, std::string& error);

/// (c) Pixels, reading the mega-pixels of the dithering styles. Returns its draws, nullopt with
/// `error` as draw_resumed.
std::optional<int> draw_pixels(const Frame& frame, std::string& error);

/// The colour of every pixel's surface, for the passes after it of a picture in colour.
void draw_surface_colour(const Frame& frame);

/// (d) Strokes (style strokes) into the ink target, which it clears for every style.
void draw_grey_strokes(const Frame& frame);

/// (d') The colour strokes of colour-pencil and brush into the colour ink target.
void draw_colour_strokes(const Frame& frame);

/// (e) Lines (--lines contour): the line mask from the pixel pass's surface texels.
void draw_lines(const Frame& frame);

/// (f) Composite: the grey picture.
void draw_composite(const Frame& frame);

/// (g) Colour (a picture in colour): the grey picture over the colour of each pixel's surface.
void draw_colour(const Frame& frame);

} // namespace hf::render::gpu_passes
