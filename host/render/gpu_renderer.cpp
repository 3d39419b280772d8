#include "host/render/gpu_renderer.hpp"

#include <algorithm>

#include "host/cpu_reference/megapixels.hpp"
#include "host/gl/gl_errors.hpp"
#include "host/render/gpu_passes/passes.hpp"
#include "host/render/gpu_passes/readback.hpp"
#include "host/render/renderer.hpp"

namespace hf::render {

namespace passes = gpu_passes;

GpuRenderer::GpuRenderer(const host::GlFunctions& gl, passes::GpuPrograms programs)
    : gl_(&gl), programs_(std::move(programs)) {
    GLint texture_size = 0;
    GLint viewport[2] = {0, 0};
    GLuint ray_progress = 0;
    gl.glCreateBuffers(1, &ray_progress);
    gl.glNamedBufferStorage(ray_progress, sizeof(passes::RayProgress), nullptr,
                            GL_DYNAMIC_STORAGE_BIT);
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
    std::optional<passes::GpuPrograms> programs = passes::build_programs(gl, model, error);
    if (!programs) {
        return std::nullopt;
    }
    GpuRenderer renderer(gl, std::move(*programs));
    if (!host::check_gl_errors(gl, "creating the GPU renderer", error)) {
        return std::nullopt;
    }
    return renderer;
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
    if (!targets_.ensure(*gl_, window.width, window.height, megapixel_size(options.style),
                         in_colour, error)) {
        return false;
    }
    passes::set_uniforms(*gl_, programs_, options, window);
    if (in_colour) {
        passes::set_colour_uniforms(*gl_, programs_, picture_options, window);
    }
    pass_ms_.clear();
    gl_->glDisable(GL_BLEND);
    gl_->glBindVertexArray(programs_.vertex_array.id());
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, passes::k_ray_progress_binding,
                          ray_progress_.id());
    if (!prepare_tape(options, window, error)) {
        return false;
    }

    passes::PassTimer timer(*gl_, pass_ms_);
    const passes::Frame frame{*gl_,      programs_,          targets_, options, picture_options,
                              in_colour, ray_progress_.id(), timer};
    passes::draw_tiles(frame);
    const std::optional<int> megapixel_draws = passes::draw_megapixels(frame, error);
    megapixel_draws_ = megapixel_draws.value_or(0);
    if (!megapixel_draws) {
        return false;
    }
    const std::optional<int> pixel_draws = passes::draw_pixels(frame, error);
    pixel_draws_ = pixel_draws.value_or(0);
    if (!pixel_draws) {
        return false;
    }
    passes::draw_surface_colour(frame);
    passes::draw_grey_strokes(frame);
    passes::draw_colour_strokes(frame);
    passes::draw_lines(frame);
    passes::draw_composite(frame);
    passes::draw_colour(frame);

    for (GLuint unit = 0; unit <= 5; ++unit) {
        gl_->glBindTextureUnit(unit, 0);
    }
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, passes::k_ray_progress_binding, 0);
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
    RenderStats stats;
    stats.pass_ms = pass_ms_;
    stats.pixel_draws = pixel_draws_;
    stats.megapixel_draws = megapixel_draws_;
    if (tape_) {
        stats.evaluation = "tape";
        stats.tape_instructions = static_cast<long long>(tape_->instructions.size());
        stats.tile_tape_instructions = static_cast<long long>(tile_tape_instructions_);
        stats.tape_tiles = tape_tiles_;
    }
    return passes::read_back(targets_, options, region, window, picture_in_colour(options.style),
                             std::move(stats), error);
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
