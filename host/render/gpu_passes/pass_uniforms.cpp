// The uniforms of every pass's program, set once per frame before the passes draw.

#include <algorithm>

#include "host/cpu_reference/colour_strokes.hpp"
#include "host/cpu_reference/edges.hpp"
#include "host/cpu_reference/marching.hpp"
#include "host/cpu_reference/megapixels.hpp"
#include "host/cpu_reference/shading.hpp"
#include "host/render/brush.hpp"
#include "host/render/camera.hpp"
#include "host/render/colour.hpp"
#include "host/render/gpu_passes/passes.hpp"
#include "host/render/uniforms.hpp"
#include "host/render/watercolour.hpp"

namespace hf::render::gpu_passes {

namespace {

/// The uniforms every program that includes styles.glsl reads.
void set_style_uniforms(const Uniforms& uniforms, const RenderOptions& options) {
    // styles.glsl's k_style_* follow the order of enum class Style.
    uniforms.set("u_style", static_cast<int>(options.style));
    // styles.glsl's k_lines_* follow the order of enum class Lines.
    uniforms.set("u_lines", static_cast<int>(options.lines));
    uniforms.set("u_variation", options.variation);
    uniforms.set("u_seed", options.seed);
}

/// camera.glsl's uniforms: the fields of Camera.
void set_camera_uniforms(const Uniforms& uniforms, const Camera& camera) {
    uniforms.set("u_width", camera.width_);
    uniforms.set("u_height", camera.height_);
    uniforms.set("u_box_min", camera.box_min_);
    uniforms.set("u_box_max", camera.box_max_);
    uniforms.set("u_centre", camera.centre_);
    uniforms.set("u_diagonal", camera.diagonal_);
    uniforms.set("u_right", camera.right_);
    uniforms.set("u_up", camera.up_);
    uniforms.set("u_forward", camera.forward_);
    uniforms.set("u_back", camera.back_);
    uniforms.set("u_perspective", camera.perspective_);
    uniforms.set("u_left", camera.left_);
    uniforms.set("u_top", camera.top_);
    uniforms.set("u_pixel_size", camera.pixel_size_);
    uniforms.set("u_start_back", camera.start_back_);
    uniforms.set("u_eye", camera.eye_);
    uniforms.set("u_tan_half_fov", camera.tan_half_fov_);
}

/// u_a: the model's parameters of `options`, as many as the model has (at least one).
std::vector<float> uniform_params(const GpuPrograms& programs, const RenderOptions& options) {
    std::vector<float> params(static_cast<std::size_t>(std::max(programs.param_count, 1)), 0.0f);
    for (std::size_t k = 0; k < params.size() && k < options.params.size(); ++k) {
        params[k] = static_cast<float>(options.params[k]);
    }
    return params;
}

} // namespace

void set_uniforms(const host::GlFunctions& gl, const GpuPrograms& programs,
                  const RenderOptions& options, const ImageRegion& window) {
    const RenderSetup setup(options);
    const Camera& camera = setup.camera_;

    const Uniforms trace(gl, programs.trace.id());
    trace.set("u_origin", window.x, window.y);
    trace.set("u_a", uniform_params(programs, options));
    set_camera_uniforms(trace, camera);
    // lighting.glsl: the fields of Lights.
    trace.set("u_light_main", setup.lights_.main);
    trace.set("u_light_has_sub", setup.lights_.has_sub);
    trace.set("u_light_sub", setup.lights_.sub);
    // marching.glsl: the fields of MarchSettings (k_marching_* follow enum class Marching).
    trace.set("u_marching", static_cast<int>(setup.march_.marching));
    trace.set("u_lipschitz", setup.march_.lipschitz);
    trace.set("u_h", setup.march_.h);
    trace.set("u_pad", setup.march_.pad);
    trace.set("u_tile_level", setup.march_.tile_level);
    double depth_lo = 0.0;
    double depth_hi = 0.0;
    box_depth_range(camera, depth_lo, depth_hi);
    trace.set("u_depth_lo", depth_lo);
    trace.set("u_depth_hi", depth_hi);
    trace.set("u_loop_probe_count", 2);
    // shading.glsl.
    trace.set("u_threshold", options.threshold);
    trace.set("u_gradient_step", setup.gradient_step_);
    set_style_uniforms(trace, options);
    trace.set("u_block", megapixel_size(options.style));
    // megapixels.glsl's k_direction_* and k_anchor_* follow enum classes StrokeDirection and
    // StrokeAnchor; particles.glsl.
    trace.set("u_stroke_direction", static_cast<int>(options.stroke_direction));
    trace.set("u_stroke_anchor", static_cast<int>(options.stroke_anchor));
    trace.set("u_hatch_direction", setup.hatch_.x, setup.hatch_.y);
    trace.set("u_particle_size", setup.particle_size_);

    const Uniforms strokes(gl, programs.strokes.id());
    strokes.set("u_origin", window.x, window.y);
    strokes.set("u_target_size", static_cast<double>(window.width),
                static_cast<double>(window.height));
    strokes.set("u_stroke_length", options.stroke_length);
    strokes.set("u_seed", options.seed);
    strokes.set("u_crosshatch", options.crosshatch);

    for (const host::GlProgram& stage : programs.line_stages) {
        const Uniforms lines(gl, stage.id());
        lines.set("u_origin", window.x, window.y);
        set_camera_uniforms(lines, camera);
        lines.set("u_line_width", options.line_width);
        lines.set("u_cos_crease", cos_crease(options));
    }

    set_style_uniforms(Uniforms(gl, programs.composite.id()), options);
}

void set_colour_uniforms(const host::GlFunctions& gl, const GpuPrograms& programs,
                         const RenderOptions& options, const ImageRegion& window) {
    const RenderSetup setup(options);
    const Uniforms surface_colour(gl, programs.surface_colour.id());
    surface_colour.set("u_origin", window.x, window.y);
    surface_colour.set("u_a", uniform_params(programs, options));
    set_camera_uniforms(surface_colour, setup.camera_);
    surface_colour.set("u_colour",
                       glm::dvec3(options.colour[0], options.colour[1], options.colour[2]));

    const Uniforms colour(gl, programs.colour.id());
    colour.set("u_shaded", grey_style(options.style) == Style::Shaded);
    colour.set("u_ink_shade", k_ink_shade);
    colour.set("u_watercolour", options.style == Style::Watercolour);
    colour.set("u_origin", window.x, window.y);
    set_camera_uniforms(colour, setup.camera_);
    colour.set("u_wash_unit", wash_unit(setup.camera_, options.zoom));
    colour.set("u_seed", options.seed);
    // The colour stroke styles (colour_strokes.hpp).
    const bool brush = options.style == Style::Brush;
    const glm::dvec3 fallback = uniform_colour(options);
    colour.set("u_colour_strokes", draws_colour_strokes(options.style));
    colour.set("u_brush", brush);
    colour.set("u_lines_contour", options.lines == Lines::Contour);
    colour.set("u_colour", fallback);
    const Uniforms strokes(gl, programs.colour_strokes.id());
    strokes.set("u_origin", window.x, window.y);
    strokes.set("u_target_size", static_cast<double>(window.width),
                static_cast<double>(window.height));
    strokes.set("u_stroke_length", options.stroke_length * (brush ? k_brush_length : 1.0));
    strokes.set("u_seed", options.seed);
    strokes.set("u_crosshatch", grey_pass_options(options).crosshatch);
    strokes.set("u_brush", brush);
    strokes.set("u_image_size", options.width, options.height);
    strokes.set("u_colour", fallback);
}

} // namespace hf::render::gpu_passes
