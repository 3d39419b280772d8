#include "host/render/gpu_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include <glm/vec3.hpp>

#include "hf2glsl/glsl_sources.hpp"
#include "host/cpu_reference/colour_strokes.hpp"
#include "host/cpu_reference/edges.hpp"
#include "host/cpu_reference/marching.hpp"
#include "host/cpu_reference/megapixels.hpp"
#include "host/cpu_reference/outline.hpp"
#include "host/cpu_reference/shading.hpp"
#include "host/cpu_reference/strokes.hpp"
#include "host/gl/gl_errors.hpp"
#include "host/gl/shader_program.hpp"
#include "host/gl/tape_buffer.hpp"
#include "host/render/brush.hpp"
#include "host/render/colour.hpp"
#include "host/render/driver_log.hpp"
#include "host/render/renderer.hpp"
#include "host/render/stopwatch.hpp"
#include "host/render/stroke_rules.hpp"
#include "host/render/uniforms.hpp"
#include "host/render/watercolour.hpp"

namespace hf::render {

namespace {

// The shader files of each program, in the order they are concatenated after "#version 450"
// (and, for the trace pass, the model). Each file needs the ones before it.
constexpr std::string_view k_trace_files[] = {
    "render/hash.glsl",      "render/bayer.glsl",        "render/camera.glsl",
    "render/lighting.glsl",  "render/stroke_rules.glsl", "render/marching.glsl",
    "render/shading.glsl",   "render/megapixels.glsl",   "render/styles.glsl",
    "render/particles.glsl", "render/trace.frag"};
constexpr std::string_view k_stroke_vertex_files[] = {
    "render/hash.glsl",       "render/stroke_rules.glsl",   "render/shading.glsl",
    "render/megapixels.glsl", "render/strokes.glsl",        "render/pencil_colour.glsl",
    "render/brush.glsl",      "render/colour_strokes.glsl", "render/stroke.vert"};
constexpr std::string_view k_stroke_fragment_files[] = {
    "render/hash.glsl", "render/stroke_rules.glsl", "render/stroke.frag"};
constexpr std::string_view k_colour_stroke_fragment_files[] = {
    "render/hash.glsl", "render/stroke_rules.glsl", "render/pencil_colour.glsl",
    "render/brush.glsl", "render/colour_stroke.frag"};
constexpr std::string_view k_lines_files[] = {"render/camera.glsl", "render/edges.glsl",
                                              "render/lines.frag"};
constexpr std::string_view k_composite_files[] = {"render/hash.glsl",         "render/bayer.glsl",
                                                  "render/stroke_rules.glsl", "render/shading.glsl",
                                                  "render/megapixels.glsl",   "render/styles.glsl",
                                                  "render/composite.frag"};
constexpr std::string_view k_surface_colour_files[] = {"render/camera.glsl",
                                                       "render/surface_colour.frag"};
constexpr std::string_view k_colour_files[] = {
    "render/hash.glsl",          "render/camera.glsl",         "render/stroke_rules.glsl",
    "render/pencil_colour.glsl", "render/colour_strokes.glsl", "render/watercolour.glsl",
    "render/colour.frag"};
// Channels of the colour target's texels (colour.frag): R, G, B, 1; and of the surface colour
// target's (surface_colour.frag): R, G, B, hit.
constexpr int k_colour_channels = 4;

// trace.frag's u_pass values.
constexpr int k_pass_megapixels = 0;
constexpr int k_pass_pixels = 1;
constexpr int k_pass_tiles = 2;

// lines.frag's k_stage values (one program each, GpuRenderer::line_stages_), and the side of
// its flag tiles.
constexpr int k_line_stage_flags = 0;
constexpr int k_line_stage_mask = 1;
constexpr int k_line_stage_flag_tiles = 2;
constexpr int k_line_stages = 3;
constexpr int k_flag_tile_size = 8;

// Channels of the pixel target's texels (styles.glsl's encode_pixel): grey + 256 class, steps,
// field evaluations, interval evaluations.
constexpr int k_pixel_channels = 4;
// styles.glsl's k_class_background and k_class_silhouette.
constexpr int k_class_background = 0;
constexpr int k_class_silhouette = 1;
// trace.frag's k_status_*: how a pixel's search ended.
constexpr int k_status_cut_short = 1;

// trace.frag's RayProgress (binding 0).
struct RayProgress {
    GLuint cut_short_rays = 0;
    GLuint advanced_rays = 0;
};
constexpr GLuint k_ray_progress_binding = 0;
// Resumed draws at most per pass and frame. Each gives every ray still searching a fresh loop
// count; a draw that gets no ray further (a single evaluation beyond the limit) ends them. The
// dense scan of the tiger (4097 grid points at most) took 18 at 64x64.
constexpr int k_max_resumed_draws = 256;
// The attachments a resumed draw of the pixel and of the mega-pixel pass reads where a search
// goes on from (trace.frag's u_resume_state): the surface texels, the second particle texels.
constexpr int k_pixel_state_attachment = 1;
constexpr int k_megapixel_state_attachment = 2;

/// The status of a pixel texel (styles.glsl's encode_pixel).
int texel_status(const float* texel) { return static_cast<int>(texel[0]) / 1024; }

/// The class of a pixel texel (styles.glsl's texel_class).
int texel_class(const float* texel) { return (static_cast<int>(texel[0]) / 256) % 4; }

/// Whether a pixel texel is not background.
bool texel_hit(const float* texel) { return texel_class(texel) != k_class_background; }
// Channels of the mega-pixel target's texels (megapixels.glsl): E, direction, counts (field
// evaluations + k_megapixel_interval_unit * interval evaluations).
constexpr int k_megapixel_channels = 4;
constexpr float k_megapixel_interval_unit = 16384.0f;
// Channels of the tile target's texels (trace.frag): depth, empty, interval evaluations, 0.
constexpr int k_tile_channels = 4;
// Field evaluations of the gradient, made by every ray with a hit that is not a cut.
constexpr int k_gradient_evaluations = 6;

/// One stage's text: "#version 450", then each part after a "#line 1 <k>" so that the driver's
/// info log numbers lines within each file and names the file by its source string number.
class StageText {
  public:
    /// Adds `text` as source string `names_.size()`, reported as `name`.
    void add(std::string name, std::string text) {
        texts_.push_back("#line 1 " + std::to_string(names_.size()) + "\n");
        texts_.push_back(std::move(text));
        texts_.push_back("\n");
        names_.push_back(std::move(name));
    }

    /// Adds every shader file of `files` (glsl_source; throws std::runtime_error when missing).
    template <std::size_t N> void add_files(const std::string_view (&files)[N]) {
        for (std::string_view file : files) {
            add(std::string(file), glsl_source(file));
        }
    }

    /// A stage that is one file with its own #version line, taken as it is.
    static StageText whole(std::string name, std::string text) {
        StageText stage;
        stage.versioned_ = false;
        stage.texts_.push_back(std::move(text));
        stage.names_.push_back(std::move(name));
        return stage;
    }

    /// The stage of `type` made of this text (its parts point into this object).
    host::ShaderStage stage(GLenum type) const {
        host::ShaderStage result{type, {}};
        if (versioned_) {
            result.parts.push_back(k_version);
        }
        result.parts.insert(result.parts.end(), texts_.begin(), texts_.end());
        return result;
    }

    /// "source strings: 0 the model, 1 render/hash.glsl, ...", to go with an info log.
    std::string legend() const {
        std::string text = "source strings:";
        for (std::size_t k = 0; k < names_.size(); ++k) {
            text += (k == 0 ? " " : ", ") + std::to_string(k) + " " + names_[k];
        }
        return text;
    }

  private:
    static constexpr std::string_view k_version = "#version 450\n";
    bool versioned_ = true;
    std::vector<std::string> texts_;
    std::vector<std::string> names_;
};

/// Builds a program of a vertex and a fragment stage; on failure `error` ends with the legend
/// of the stage that failed. When `model` is given, source string 0 of the fragment stage is its
/// GLSL: the driver's errors about it come first, as diagnostics at the model's statements.
std::optional<host::GlProgram> build(const host::GlFunctions& gl, const StageText& vertex,
                                     const StageText& fragment, const char* what,
                                     const CompileResult* model, std::string& error) {
    const host::ShaderStage stages[] = {vertex.stage(GL_VERTEX_SHADER),
                                        fragment.stage(GL_FRAGMENT_SHADER)};
    std::optional<host::GlProgram> program = host::build_program(gl, stages, error);
    if (!program) {
        const bool vertex_failed = error.rfind("vertex", 0) == 0;
        const std::string at_model =
            model != nullptr && !vertex_failed ? map_driver_log(error, 0, *model) : "";
        error = std::string("the ") + what + " shaders did not build: " + error + "(" +
                (vertex_failed ? vertex : fragment).legend() + ")";
        if (!at_model.empty()) {
            error = "the GL driver rejected the GLSL made from the model:\n" + at_model + error;
        }
    }
    return program;
}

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

std::size_t texel_count(int width, int height) {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

} // namespace

GpuRenderer::GpuRenderer(const host::GlFunctions& gl, host::GlProgram trace,
                         host::GlProgram strokes, std::vector<host::GlProgram> line_stages,
                         host::GlProgram composite, host::GlVertexArray vertex_array,
                         int param_count)
    : gl_(&gl), trace_(std::move(trace)), strokes_(std::move(strokes)),
      line_stages_(std::move(line_stages)), composite_(std::move(composite)),
      vertex_array_(std::move(vertex_array)), param_count_(param_count) {
    GLint texture_size = 0;
    GLint viewport[2] = {0, 0};
    GLuint ray_progress = 0;
    gl.glCreateBuffers(1, &ray_progress);
    gl.glNamedBufferStorage(ray_progress, sizeof(RayProgress), nullptr, GL_DYNAMIC_STORAGE_BIT);
    ray_progress_ = host::GlBuffer(gl, ray_progress);
    gl.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture_size);
    gl.glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    max_image_size_ = std::min({k_max_image_size, static_cast<int>(texture_size),
                                static_cast<int>(viewport[0]), static_cast<int>(viewport[1])});
}

std::optional<GpuRenderer> GpuRenderer::create(const host::GlFunctions& gl,
                                               const CompileResult& model, std::string& error) {
    if (!model.ok) {
        error = "the GPU renderer needs a model that compiled";
        return std::nullopt;
    }
    StageText fullscreen;
    StageText trace;
    StageText stroke_vertex;
    StageText colour_stroke_vertex;
    StageText stroke_fragment;
    StageText colour_stroke_fragment;
    StageText line_stages[k_line_stages];
    StageText composite;
    StageText surface_colour;
    StageText colour;
    const bool has_colour = model_has_colour(model);
    try {
        fullscreen =
            StageText::whole("render/fullscreen.vert", glsl_source("render/fullscreen.vert"));
        trace.add("the model", model.glsl);
        trace.add_files(k_trace_files);
        // stroke.vert's k_colour_strokes: the grey and the colour stroke pass are a program each.
        stroke_vertex.add("the stroke pass", "const bool k_colour_strokes = false;\n");
        stroke_vertex.add_files(k_stroke_vertex_files);
        colour_stroke_vertex.add("the stroke pass", "const bool k_colour_strokes = true;\n");
        colour_stroke_vertex.add_files(k_stroke_vertex_files);
        stroke_fragment.add_files(k_stroke_fragment_files);
        colour_stroke_fragment.add_files(k_colour_stroke_fragment_files);
        for (int stage = 0; stage < k_line_stages; ++stage) {
            line_stages[stage].add("the line stage",
                                   "const int k_stage = " + std::to_string(stage) + ";\n");
            line_stages[stage].add_files(k_lines_files);
        }
        composite.add_files(k_composite_files);
        // A model without s is drawn in colour only in the colour styles, in u_colour.
        surface_colour.add(has_colour ? "the model" : "the uniform colour",
                           has_colour ? model.glsl : std::string("#define HF_UNIFORM_COLOUR\n"));
        surface_colour.add_files(k_surface_colour_files);
        colour.add_files(k_colour_files);
    } catch (const std::runtime_error& e) {
        error = std::string("the renderer's shaders are missing: ") + e.what();
        return std::nullopt;
    }
    std::optional<host::GlProgram> trace_program =
        build(gl, fullscreen, trace, "ray tracing", &model, error);
    if (!trace_program) {
        return std::nullopt;
    }
    std::optional<host::GlProgram> stroke_program =
        build(gl, stroke_vertex, stroke_fragment, "stroke", nullptr, error);
    if (!stroke_program) {
        return std::nullopt;
    }
    std::vector<host::GlProgram> line_programs;
    for (const StageText& stage : line_stages) {
        std::optional<host::GlProgram> program =
            build(gl, fullscreen, stage, "line", nullptr, error);
        if (!program) {
            return std::nullopt;
        }
        line_programs.push_back(std::move(*program));
    }
    std::optional<host::GlProgram> composite_program =
        build(gl, fullscreen, composite, "composite", nullptr, error);
    if (!composite_program) {
        return std::nullopt;
    }
    std::optional<host::GlProgram> surface_colour_program = build(
        gl, fullscreen, surface_colour, "surface colour", has_colour ? &model : nullptr, error);
    if (!surface_colour_program) {
        return std::nullopt;
    }
    std::optional<host::GlProgram> colour_program =
        build(gl, fullscreen, colour, "colour", nullptr, error);
    if (!colour_program) {
        return std::nullopt;
    }
    std::optional<host::GlProgram> colour_stroke_program =
        build(gl, colour_stroke_vertex, colour_stroke_fragment, "colour stroke", nullptr, error);
    if (!colour_stroke_program) {
        return std::nullopt;
    }
    GLuint vertex_array = 0;
    gl.glCreateVertexArrays(1, &vertex_array);
    GpuRenderer renderer(gl, std::move(*trace_program), std::move(*stroke_program),
                         std::move(line_programs), std::move(*composite_program),
                         host::GlVertexArray(gl, vertex_array), model.info.param_count);
    renderer.surface_colour_ = std::move(surface_colour_program);
    renderer.colour_ = std::move(colour_program);
    renderer.colour_strokes_ = std::move(colour_stroke_program);
    renderer.model_has_colour_ = has_colour;
    if (!host::check_gl_errors(gl, "creating the GPU renderer", error)) {
        return std::nullopt;
    }
    return renderer;
}

void GpuRenderer::release_targets() {
    tiles_.reset();
    megapixels_.reset();
    pixels_.reset();
    resume_.reset();
    ink_.reset();
    edge_flags_.reset();
    flag_tiles_.reset();
    line_mask_.reset();
    image_.reset();
    colour_target_.reset();
    surface_colour_target_.reset();
    colour_ink_.reset();
}

bool GpuRenderer::ensure_targets(int width, int height, int block, bool colour,
                                 std::string& error) {
    if (width == width_ && height == height_ && block == block_ && (!colour || colour_target_)) {
        return true;
    }
    width_ = 0;
    release_targets();
    // The three trace passes draw into three attachments each (trace.frag's o_texel, o_surface
    // and o_particles) of one format: llvmpipe compiles a shader variant per combination of
    // target formats.
    tiles_ =
        host::FloatTarget::create(*gl_, megapixel_count(width, k_tile_size),
                                  megapixel_count(height, k_tile_size), k_tile_channels, error, 3);
    if (tiles_) {
        megapixels_ = host::FloatTarget::create(*gl_, megapixel_count(width, block),
                                                megapixel_count(height, block),
                                                k_megapixel_channels, error, 3);
    }
    if (megapixels_) {
        pixels_ = host::FloatTarget::create(*gl_, width, height, k_pixel_channels, error, 3);
    }
    // resume_ is made by the first resumed draw (draw_resumed): most pictures need none, and
    // on llvmpipe every byte of a new texture costs (it is cleared, and its pages are new).
    if (pixels_) {
        ink_ = host::FloatTarget::create(*gl_, width, height, 1, error);
    }
    if (ink_) {
        edge_flags_ = host::FloatTarget::create(*gl_, width, height, 1, error);
    }
    if (edge_flags_) {
        flag_tiles_ =
            host::FloatTarget::create(*gl_, megapixel_count(width, k_flag_tile_size),
                                      megapixel_count(height, k_flag_tile_size), 1, error);
    }
    if (flag_tiles_) {
        line_mask_ = host::FloatTarget::create(*gl_, width, height, 1, error);
    }
    if (line_mask_) {
        image_ = host::FloatTarget::create(*gl_, width, height, 1, error);
    }
    if (image_ && colour) {
        surface_colour_target_ =
            host::FloatTarget::create(*gl_, width, height, k_colour_channels, error);
    }
    if (surface_colour_target_) {
        colour_ink_ = host::FloatTarget::create(*gl_, width, height, k_colour_channels, error);
    }
    if (colour_ink_) {
        colour_target_ = host::FloatTarget::create(*gl_, width, height, k_colour_channels, error);
    }
    if (!image_ || (colour && !colour_target_) ||
        !host::check_gl_errors(*gl_, "creating the render targets", error)) {
        error = "cannot make the " + std::to_string(width) + "x" + std::to_string(height) +
                " render targets: " + error;
        release_targets();
        return false;
    }
    width_ = width;
    height_ = height;
    block_ = block;
    return true;
}

std::vector<float> GpuRenderer::uniform_params(const RenderOptions& options) const {
    std::vector<float> params(static_cast<std::size_t>(std::max(param_count_, 1)), 0.0f);
    for (std::size_t k = 0; k < params.size() && k < options.params.size(); ++k) {
        params[k] = static_cast<float>(options.params[k]);
    }
    return params;
}

void GpuRenderer::set_uniforms(const RenderOptions& options, const ImageRegion& window) const {
    const RenderSetup setup(options);
    const Camera& camera = setup.camera_;

    const Uniforms trace(*gl_, trace_.id());
    trace.set("u_origin", window.x, window.y);
    trace.set("u_a", uniform_params(options));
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

    const Uniforms strokes(*gl_, strokes_.id());
    strokes.set("u_origin", window.x, window.y);
    strokes.set("u_target_size", static_cast<double>(window.width),
                static_cast<double>(window.height));
    strokes.set("u_stroke_length", options.stroke_length);
    strokes.set("u_seed", options.seed);
    strokes.set("u_crosshatch", options.crosshatch);

    for (const host::GlProgram& stage : line_stages_) {
        const Uniforms lines(*gl_, stage.id());
        lines.set("u_origin", window.x, window.y);
        set_camera_uniforms(lines, camera);
        lines.set("u_line_width", options.line_width);
        lines.set("u_cos_crease", cos_crease(options));
    }

    set_style_uniforms(Uniforms(*gl_, composite_.id()), options);
}

void GpuRenderer::set_colour_uniforms(const RenderOptions& options,
                                      const ImageRegion& window) const {
    const RenderSetup setup(options);
    const Uniforms surface_colour(*gl_, surface_colour_->id());
    surface_colour.set("u_origin", window.x, window.y);
    surface_colour.set("u_a", uniform_params(options));
    set_camera_uniforms(surface_colour, setup.camera_);
    surface_colour.set("u_colour",
                       glm::dvec3(options.colour[0], options.colour[1], options.colour[2]));

    const Uniforms colour(*gl_, colour_->id());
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
    const Uniforms strokes(*gl_, colour_strokes_->id());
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

void GpuRenderer::draw_strokes(GLuint program, const host::FloatTarget& target) const {
    target.bind();
    gl_->glEnable(GL_BLEND);
    gl_->glBlendEquation(GL_MIN);
    gl_->glUseProgram(program);
    gl_->glBindTextureUnit(0, megapixels_->texture());
    gl_->glBindTextureUnit(1, megapixels_->texture(1));
    gl_->glBindTextureUnit(2, megapixels_->texture(2));
    gl_->glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4,
                               megapixels_->width() * megapixels_->height() * k_max_block_strokes);
    gl_->glDisable(GL_BLEND);
}

void GpuRenderer::draw_fullscreen(GLuint program, const host::FloatTarget& target) const {
    target.bind();
    gl_->glUseProgram(program);
    gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
}

int GpuRenderer::draw_resumed(const RenderOptions& options, const host::FloatTarget& target,
                              int state_attachment, std::string& error) {
    const Uniforms trace(*gl_, trace_.id());
    const RayProgress none;
    RayProgress progress;
    int resumed = 0;
    for (; resumed <= k_max_resumed_draws; ++resumed) {
        if (resumed > 0) {
            if (!resume_) {
                resume_ = host::FloatTarget::create(*gl_, pixels_->width(), pixels_->height(),
                                                    k_pixel_channels, error, 2);
                if (!resume_) {
                    error = "cannot make the target of the resumed draws: " + error;
                    return 0;
                }
            }
            // The rays cut short go on from their texels (trace.frag reads the copies on units 2
            // and 3; the others discard, keeping their texels).
            gl_->glBindTextureUnit(2, resume_->texture(0));
            gl_->glBindTextureUnit(3, resume_->texture(1));
            const int attachments[] = {0, state_attachment};
            for (int unit = 0; unit < 2; ++unit) {
                gl_->glCopyImageSubData(target.texture(attachments[unit]), GL_TEXTURE_2D, 0, 0, 0,
                                        0, resume_->texture(unit), GL_TEXTURE_2D, 0, 0, 0, 0,
                                        target.width(), target.height(), 1);
            }
        }
        trace.set("u_resume", resumed > 0 ? 1 : 0);
        gl_->glNamedBufferSubData(ray_progress_.id(), 0, sizeof(none), &none);
        draw_fullscreen(trace_.id(), target);
        if (options.marching == Marching::Lipschitz) {
            break; // the Lipschitz stepping is not resumed
        }
        gl_->glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        gl_->glGetNamedBufferSubData(ray_progress_.id(), 0, sizeof(progress), &progress);
        if (progress.cut_short_rays == 0 || (resumed > 0 && progress.advanced_rays == 0)) {
            break;
        }
    }
    trace.set("u_resume", 0);
    return std::min(resumed, k_max_resumed_draws) + 1;
}

bool GpuRenderer::draw(const RenderOptions& options, std::string& error) {
    return draw_window(options, whole_image(options), error);
}

bool GpuRenderer::draw_window(const RenderOptions& picture_options, const ImageRegion& window,
                              std::string& error) {
    // Every pass but the colour pass draws the grey picture of the style's grey style.
    const RenderOptions options = grey_pass_options(picture_options);
    const bool in_colour = picture_in_colour(picture_options.style);
    if (!check_image_size(options, error)) {
        return false;
    }
    if (options.width > max_image_size_ || options.height > max_image_size_) {
        error = "the image size " + std::to_string(options.width) + "x" +
                std::to_string(options.height) + " is too large for this GL: at most " +
                std::to_string(max_image_size_) +
                " pixels per side (GL_MAX_TEXTURE_SIZE, GL_MAX_VIEWPORT_DIMS)";
        return false;
    }
    const int block = megapixel_size(options.style);
    if (!ensure_targets(window.width, window.height, block, in_colour, error)) {
        return false;
    }
    set_uniforms(options, window);
    if (in_colour) {
        set_colour_uniforms(picture_options, window);
    }
    pass_ms_.clear();
    const GLuint trace = trace_.id();
    const Uniforms trace_uniforms(*gl_, trace);
    gl_->glDisable(GL_BLEND);
    gl_->glBindVertexArray(vertex_array_.id());
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, k_ray_progress_binding, ray_progress_.id());
    if (!prepare_tape(options, window, error)) {
        return false;
    }
    // Units 2 and 3 hold a resumed draw's input (resume_, draw_resumed); the other draws of the
    // trace program have RGBA32F textures bound there too (the variant, below): attachments of
    // a target the pass does not draw to, which it does not read.
    gl_->glBindTextureUnit(2, pixels_->texture(1));
    gl_->glBindTextureUnit(3, pixels_->texture(2));
    // Every pass waits for the GPU before its time is taken (glFinish), so each time is the
    // pass's own.
    Clock::time_point start = Clock::now();
    auto end_pass = [&](const char* name) {
        gl_->glFinish();
        pass_ms_.emplace_back(name, milliseconds_since(start));
        start = Clock::now();
    };

    // Every pass of the trace program has RGBA32F textures bound to both of its units, also
    // those it does not read (targets not drawn to in that pass): llvmpipe compiles a shader
    // variant for every combination of bound texture formats, and a large model takes seconds
    // to compile, so the passes share one variant.
    // (a) Tiles.
    if (options.marching == Marching::Interval) {
        trace_uniforms.set("u_pass", k_pass_tiles);
        gl_->glBindTextureUnit(0, pixels_->texture());
        gl_->glBindTextureUnit(1, megapixels_->texture());
        draw_fullscreen(trace, *tiles_);
        end_pass("tiles");
    }
    // (b) Mega-pixels, starting from the tiles' bounds.
    gl_->glBindTextureUnit(1, tiles_->texture());
    megapixel_draws_ = 0;
    if (uses_megapixels(options.style)) {
        trace_uniforms.set("u_pass", k_pass_megapixels);
        gl_->glBindTextureUnit(0, pixels_->texture());
        megapixel_draws_ = draw_resumed(options, *megapixels_, k_megapixel_state_attachment, error);
        if (megapixel_draws_ == 0) {
            return false;
        }
        end_pass("megapixels");
    }
    // (c) Pixels, reading the mega-pixels of the dithering styles.
    trace_uniforms.set("u_pass", k_pass_pixels);
    gl_->glBindTextureUnit(0, megapixels_->texture());
    gl_->glBindTextureUnit(2, tiles_->texture(1));
    gl_->glBindTextureUnit(3, tiles_->texture(2));
    pixel_draws_ = draw_resumed(options, *pixels_, k_pixel_state_attachment, error);
    if (pixel_draws_ == 0) {
        return false;
    }
    end_pass("pixels");
    // The colour of every pixel's surface, for the passes after it of a picture in colour.
    if (in_colour) {
        gl_->glBindTextureUnit(0, pixels_->texture(1));
        draw_fullscreen(surface_colour_->id(), *surface_colour_target_);
        end_pass("surface colour");
    }
    // (d) Strokes: up to k_max_block_strokes quads per block, the darkest ink wins.
    const float white = 1.0f;
    gl_->glClearNamedFramebufferfv(ink_->framebuffer(), GL_COLOR, 0, &white);
    if (options.style == Style::Strokes) {
        draw_strokes(strokes_.id(), *ink_);
        end_pass("strokes");
    }
    // (d') The colour strokes of colour-pencil and brush, each in its pencil's colour: the
    // per-channel minimum of their ink (colour_stroke.frag).
    if (draws_colour_strokes(picture_options.style)) {
        const float paper[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        gl_->glClearNamedFramebufferfv(colour_ink_->framebuffer(), GL_COLOR, 0, paper);
        gl_->glBindTextureUnit(3, surface_colour_target_->texture());
        draw_strokes(colour_strokes_->id(), *colour_ink_);
        end_pass("colour strokes");
    }
    // (e) Lines (--lines contour), from the pixel pass's surface texels.
    // Three draws, one program each: each pixel's edge flags, then which 8x8 tiles hold any
    // (lines.frag), then the line mask, whose pixels skip the search of their neighbourhood
    // where no tile within reach has flags.
    if (options.lines == Lines::Contour) {
        gl_->glBindTextureUnit(0, pixels_->texture(1));
        draw_fullscreen(line_stages_[k_line_stage_flags].id(), *edge_flags_);
        gl_->glBindTextureUnit(1, edge_flags_->texture());
        draw_fullscreen(line_stages_[k_line_stage_flag_tiles].id(), *flag_tiles_);
        gl_->glBindTextureUnit(2, flag_tiles_->texture());
        draw_fullscreen(line_stages_[k_line_stage_mask].id(), *line_mask_);
        end_pass("lines");
    }
    // (f) Composite.
    gl_->glBindTextureUnit(0, pixels_->texture());
    gl_->glBindTextureUnit(1, ink_->texture());
    gl_->glBindTextureUnit(2, line_mask_->texture());
    draw_fullscreen(composite_.id(), *image_);
    end_pass("composite");
    // (g) Colour, for a model with s or a colour style: the grey picture over the colour of each
    // pixel's surface.
    if (in_colour) {
        gl_->glBindTextureUnit(0, image_->texture());
        gl_->glBindTextureUnit(1, surface_colour_target_->texture());
        gl_->glBindTextureUnit(2, pixels_->texture(1));
        gl_->glBindTextureUnit(3, colour_ink_->texture());
        gl_->glBindTextureUnit(4, line_mask_->texture());
        gl_->glBindTextureUnit(5, pixels_->texture());
        draw_fullscreen(colour_->id(), *colour_target_);
        end_pass("colour");
    }

    gl_->glBindTextureUnit(0, 0);
    gl_->glBindTextureUnit(1, 0);
    gl_->glBindTextureUnit(2, 0);
    gl_->glBindTextureUnit(3, 0);
    gl_->glBindTextureUnit(4, 0);
    gl_->glBindTextureUnit(5, 0);
    gl_->glBindTextureUnit(4, 0);
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, k_ray_progress_binding, 0);
    gl_->glUseProgram(0);
    gl_->glBindVertexArray(0);
    gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    return host::check_gl_errors(*gl_, "drawing the frame", error);
}

std::optional<RenderResult> GpuRenderer::render(const RenderOptions& options, std::string& error) {
    return render(options, whole_image(options), error);
}

std::optional<RenderResult> GpuRenderer::render(const RenderOptions& options,
                                                const ImageRegion& region, std::string& error) {
    if (!check_image_size(options, error)) {
        return std::nullopt;
    }
    if (region.width < 1 || region.height < 1 || region.x < 0 || region.y < 0 ||
        region.right() > options.width || region.bottom() > options.height) {
        error = "the region " + std::to_string(region.width) + "x" + std::to_string(region.height) +
                " at " + std::to_string(region.x) + "," + std::to_string(region.y) +
                " is not a part of the " + std::to_string(options.width) + "x" +
                std::to_string(options.height) + " image";
        return std::nullopt;
    }
    const ImageRegion window = render_window(region, options);
    if (!draw_window(options, window, error)) {
        return std::nullopt;
    }
    const bool in_colour = picture_in_colour(options.style);
    const RenderOptions grey = grey_pass_options(options);
    const Clock::time_point readback_start = Clock::now();
    std::optional<std::vector<float>> blocks;
    std::optional<std::vector<float>> particles_01;
    std::optional<std::vector<float>> particles_2;
    if (uses_megapixels(grey.style)) {
        blocks = megapixels_->read_back(error);
        particles_01 = blocks ? megapixels_->read_back(error, 1) : std::nullopt;
        particles_2 = particles_01 ? megapixels_->read_back(error, 2) : std::nullopt;
        if (!particles_2) {
            return std::nullopt;
        }
    }
    // The colour strokes' pencils come from the surface colours, as stroke.vert takes them; so
    // do the --svg colours of the strokes style's strokes of a model in colour.
    const bool colour_strokes = draws_colour_strokes(options.style);
    const bool tinted_strokes = in_colour && !colour_strokes && grey.style == Style::Strokes;
    ColourWindow surface_colours{window, glm::ivec2(options.width, options.height), {}};
    if (colour_strokes || tinted_strokes) {
        std::optional<std::vector<float>> texels = surface_colour_target_->read_back(error);
        if (!texels) {
            return std::nullopt;
        }
        surface_colours.texels.reserve(window.pixel_count());
        for (std::size_t k = 0; k < window.pixel_count(); ++k) {
            const float* texel = texels->data() + k_colour_channels * k;
            surface_colours.texels.emplace_back(texel[0], texel[1], texel[2], texel[3]);
        }
    }
    std::optional<std::vector<float>> tiles;
    if (options.marching == Marching::Interval) {
        tiles = tiles_->read_back(error);
        if (!tiles) {
            return std::nullopt;
        }
    }

    RenderResult result;
    RenderStats& stats = result.stats;
    stats.pass_ms = pass_ms_;
    stats.pixel_draws = pixel_draws_;
    stats.megapixel_draws = megapixel_draws_;
    if (tape_) {
        stats.evaluation = "tape";
        stats.tape_instructions = static_cast<long long>(tape_->instructions.size());
        stats.tile_tape_instructions = static_cast<long long>(tile_tape_instructions_);
        stats.tape_tiles = tape_tiles_;
    }
    auto add_ray = [&](long long steps, long long evaluations, long long intervals) {
        ++stats.rays;
        stats.total_steps += steps;
        stats.max_steps = std::max(stats.max_steps, steps);
        stats.field_evaluations += evaluations;
        stats.interval_evaluations += intervals;
    };

    // The cells (tiles, blocks) of a target of the window whose top-left pixel is in the region.
    auto for_owned_cells = [&](const host::FloatTarget& target, int size, auto&& visit) {
        const int first_x = window.x / size;
        const int first_y = window.y / size;
        for (int cy = 0; cy < target.height(); ++cy) {
            for (int cx = 0; cx < target.width(); ++cx) {
                if (owns_cell(region, size, first_x + cx, first_y + cy)) {
                    visit(first_x + cx, first_y + cy,
                          texel_count(target.width(), cy) + static_cast<std::size_t>(cx));
                }
            }
        }
    };
    if (tiles) {
        for_owned_cells(*tiles_, k_tile_size, [&](int, int, std::size_t at) {
            stats.interval_evaluations +=
                static_cast<long long>((*tiles)[k_tile_channels * at + 2]);
        });
    }

    // The mega-pixels, in the CPU reference's form: the strokes and their counters.
    if (blocks) {
        for_owned_cells(*megapixels_, block_, [&](int bx, int by, std::size_t at) {
            const float* texel = blocks->data() + k_megapixel_channels * at;
            MegaPixel block;
            block.has_centre = texel[1] != 0.0f || texel[2] != 0.0f;
            block.e = texel[0];
            block.direction =
                block.has_centre ? glm::dvec2(texel[1], texel[2]) : glm::dvec2(1.0, 0.0);
            const float* p01 = particles_01->data() + k_megapixel_channels * at;
            const float* p2 = particles_2->data() + k_megapixel_channels * at;
            block.particles = {glm::dvec2(p01[0], p01[1]), glm::dvec2(p01[2], p01[3]),
                               glm::dvec2(p2[0], p2[1])};
            block.particle_count = static_cast<int>(p2[2]);
            const auto intervals =
                static_cast<long long>(std::floor(texel[3] / k_megapixel_interval_unit));
            const auto evaluations = static_cast<long long>(texel[3]) -
                                     intervals * static_cast<long long>(k_megapixel_interval_unit);
            add_ray(evaluations - (block.has_centre ? k_gradient_evaluations : 0), evaluations,
                    intervals);
            if (grey.style == Style::Strokes) {
                const BlockStrokes strokes =
                    colour_strokes   ? colour_block_strokes(block, bx, by, options, surface_colours)
                    : tinted_strokes ? tinted_block_strokes(block, bx, by, grey, surface_colours)
                                     : block_strokes(block, bx, by, grey);
                result.strokes.insert(result.strokes.end(), strokes.segments.begin(),
                                      strokes.segments.begin() + strokes.count);
            }
        });
    }

    // The picture, the hit mask, the hits' t and the per-pixel counters of the region, read one
    // channel of the window at a time into `scratch`: on llvmpipe a read-back costs by the new
    // memory it fills (a page fault per 4 KiB), which the window-sized targets' whole texels
    // made most of the frame's read-back time.
    const std::size_t count = region.pixel_count();
    std::vector<float> scratch(window.pixel_count());
    auto read = [&](const host::FloatTarget& target, int attachment, int channel) {
        return target.read_channel(attachment, channel, scratch, error);
    };
    // Calls visit(k, at) for pixel k of the region, texel `at` of the window.
    auto for_region = [&](auto&& visit) {
        for (int y = 0; y < region.height; ++y) {
            for (int x = 0; x < region.width; ++x) {
                visit(texel_count(region.width, y) + static_cast<std::size_t>(x),
                      texel_count(window.width, region.y - window.y + y) +
                          static_cast<std::size_t>(region.x - window.x + x));
            }
        }
    };
    result.image.width = region.width;
    result.image.height = region.height;
    result.image.pixels.resize(count);
    if (!read(*image_, 0, 0)) {
        return std::nullopt;
    }
    for_region([&](std::size_t k, std::size_t at) {
        result.image.pixels[k] = static_cast<std::uint8_t>(scratch[at]);
    });
    if (in_colour) {
        result.colour.resize(3 * count);
        for (int c = 0; c < 3; ++c) {
            if (!read(*colour_target_, 0, c)) {
                return std::nullopt;
            }
            for_region([&](std::size_t k, std::size_t at) {
                result.colour[3 * k + static_cast<std::size_t>(c)] = colour_byte(scratch[at]);
            });
        }
    }
    // Channel 0 of the pixel texels: grey, class and status (styles.glsl's encode_pixel).
    result.hit_mask.assign(count, 0);
    result.line_ink.assign(count, 0);
    if (!read(*pixels_, 0, 0)) {
        return std::nullopt;
    }
    const bool line_mask = options.lines == Lines::Contour;
    for_region([&](std::size_t k, std::size_t at) {
        const float* texel = &scratch[at];
        result.hit_mask[k] = texel_hit(texel) ? 1 : 0;
        // As composite.frag inks them.
        if (grey.style != Style::Shaded && !line_mask) {
            result.line_ink[k] = texel_class(texel) == k_class_silhouette ? 1 : 0;
        }
        stats.cut_short += texel_status(texel) == k_status_cut_short ? 1 : 0;
    });
    if (line_mask) {
        if (!read(*line_mask_, 0, 0)) {
            return std::nullopt;
        }
        if (grey.style != Style::Shaded) {
            for_region([&](std::size_t k, std::size_t at) {
                result.line_ink[k] = scratch[at] > 0.5f ? 1 : 0;
            });
        }
    }
    // Channels 1 to 3: the ray's steps, field and interval evaluations.
    stats.rays += static_cast<long long>(count);
    for (int c = 1; c <= 3; ++c) {
        if (!read(*pixels_, 0, c)) {
            return std::nullopt;
        }
        long long total = 0;
        for_region([&](std::size_t, std::size_t at) {
            const auto value = static_cast<long long>(scratch[at]);
            total += value;
            if (c == 1) {
                stats.max_steps = std::max(stats.max_steps, value);
            }
        });
        (c == 1   ? stats.total_steps
         : c == 2 ? stats.field_evaluations
                  : stats.interval_evaluations) += total;
    }
    // t of the surface texels, last: a whole window's scratch becomes hit_t.
    if (!read(*pixels_, 1, 3)) {
        return std::nullopt;
    }
    if (region == window) {
        result.hit_t = std::move(scratch);
    } else {
        result.hit_t.resize(count);
        for_region([&](std::size_t k, std::size_t at) { result.hit_t[k] = scratch[at]; });
    }
    stats.pixels = static_cast<long long>(count);
    stats.hits = std::count(result.hit_mask.begin(), result.hit_mask.end(), std::uint8_t{1});
    stats.mean_steps =
        stats.rays > 0 ? static_cast<double>(stats.total_steps) / static_cast<double>(stats.rays)
                       : 0.0;
    stats.pass_ms.emplace_back("readback", milliseconds_since(readback_start));

    const Clock::time_point outline_start = Clock::now();
    result.outlines = trace_outlines(result.hit_mask, region.width, region.height);
    const glm::dvec2 corner(region.x, region.y);
    for (std::vector<glm::dvec2>& outline : result.outlines) {
        for (glm::dvec2& point : outline) {
            point += corner;
        }
    }
    stats.pass_ms.emplace_back("outlines", milliseconds_since(outline_start));
    return result;
}

std::optional<RenderResult> GpuRenderer::dense_hits(const RenderOptions& options,
                                                    std::string& error) {
    RenderOptions dense = options;
    dense.marching = Marching::Dense;
    dense.style = Style::Silhouette;
    dense.lines = Lines::Paper;
    std::optional<RenderResult> result = render(dense, error);
    if (result && result->stats.cut_short > 0) {
        error = std::to_string(result->stats.cut_short) +
                " rays of the dense scan are still cut short after " +
                std::to_string(result->stats.pixel_draws) + " draws";
        return std::nullopt;
    }
    return result;
}

} // namespace hf::render
