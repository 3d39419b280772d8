#include "host/render/gpu_passes/targets.hpp"

#include "host/cpu_reference/marching.hpp"
#include "host/cpu_reference/megapixels.hpp"
#include "host/gl/gl_errors.hpp"
#include "host/render/gpu_passes/texels.hpp"

namespace hf::render::gpu_passes {

void GpuTargets::release() {
    tiles.reset();
    megapixels.reset();
    pixels.reset();
    resume.reset();
    ink.reset();
    edge_flags.reset();
    flag_tiles.reset();
    line_mask.reset();
    image.reset();
    colour.reset();
    surface_colour.reset();
    colour_ink.reset();
}

bool GpuTargets::ensure(const host::GlFunctions& gl, int new_width, int new_height, int new_block,
                        bool in_colour, std::string& error) {
    if (new_width == width && new_height == height && new_block == block &&
        (!in_colour || colour)) {
        return true;
    }
    width = 0;
    release();
    // The three trace passes draw into three attachments each (trace.frag's o_texel, o_surface
    // and o_particles) of one format: llvmpipe compiles a shader variant per combination of
    // target formats.
    tiles = host::FloatTarget::create(gl, megapixel_count(new_width, k_tile_size),
                                      megapixel_count(new_height, k_tile_size), k_tile_channels,
                                      error, 3);
    if (tiles) {
        megapixels = host::FloatTarget::create(gl, megapixel_count(new_width, new_block),
                                               megapixel_count(new_height, new_block),
                                               k_megapixel_channels, error, 3);
    }
    if (megapixels) {
        pixels = host::FloatTarget::create(gl, new_width, new_height, k_pixel_channels, error, 3);
    }
    // resume is made by the first resumed draw (draw_resumed): most pictures need none, and
    // on llvmpipe every byte of a new texture costs (it is cleared, and its pages are new).
    if (pixels) {
        ink = host::FloatTarget::create(gl, new_width, new_height, 1, error);
    }
    if (ink) {
        edge_flags = host::FloatTarget::create(gl, new_width, new_height, 1, error);
    }
    if (edge_flags) {
        flag_tiles =
            host::FloatTarget::create(gl, megapixel_count(new_width, k_flag_tile_size),
                                      megapixel_count(new_height, k_flag_tile_size), 1, error);
    }
    if (flag_tiles) {
        line_mask = host::FloatTarget::create(gl, new_width, new_height, 1, error);
    }
    if (line_mask) {
        image = host::FloatTarget::create(gl, new_width, new_height, 1, error);
    }
    if (image && in_colour) {
        surface_colour =
            host::FloatTarget::create(gl, new_width, new_height, k_colour_channels, error);
    }
    if (surface_colour) {
        colour_ink = host::FloatTarget::create(gl, new_width, new_height, k_colour_channels, error);
    }
    if (colour_ink) {
        colour = host::FloatTarget::create(gl, new_width, new_height, k_colour_channels, error);
    }
    if (!image || (in_colour && !colour) ||
        !host::check_gl_errors(gl, "creating the render targets", error)) {
        error = "cannot make the " + std::to_string(new_width) + "x" + std::to_string(new_height) +
                " render targets: " + error;
        release();
        return false;
    }
    width = new_width;
    height = new_height;
    block = new_block;
    return true;
}

} // namespace hf::render::gpu_passes
