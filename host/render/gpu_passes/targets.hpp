#pragma once
// The GPU renderer's render targets, one per pass, kept between frames of one size.

#include <optional>
#include <string>

#include "host/gl/float_target.hpp"

namespace hf::render::gpu_passes {

/// The targets of a W x H window with n x n mega-pixels. Every target stores the window's top
/// row first; those of the tile, mega-pixel and pixel passes have three RGBA32F attachments
/// each (trace.frag's o_texel, o_surface and o_particles).
struct GpuTargets {
    /// (Re)creates the targets for a W x H window with n x n mega-pixels when they differ, and
    /// the colour targets when `colour` asks for them and there are none. Returns false, sets
    /// `error` and drops every target when one cannot be made.
    bool ensure(const host::GlFunctions& gl, int width, int height, int block, bool colour,
                std::string& error);

    /// Drops every target.
    void release();

    int width = 0;
    int height = 0;
    int block = 0;
    std::optional<host::FloatTarget> tiles;
    std::optional<host::FloatTarget> megapixels;
    std::optional<host::FloatTarget> pixels;
    /// A copy of the first and the state attachment of the pixel or the mega-pixel target,
    /// which a resumed draw reads (W x H, the mega-pixel target's texels at its top left); made
    /// by the first resumed draw.
    std::optional<host::FloatTarget> resume;
    std::optional<host::FloatTarget> ink;
    /// The line pass's edge flags of every pixel (lines.frag, stage 0).
    std::optional<host::FloatTarget> edge_flags;
    /// Per k_flag_tile_size tile of the image: 1 where a pixel of it has edge flags (lines.frag).
    std::optional<host::FloatTarget> flag_tiles;
    std::optional<host::FloatTarget> line_mask;
    std::optional<host::FloatTarget> image;
    /// The colour pass's RGBA per pixel (made by the first picture in colour).
    std::optional<host::FloatTarget> colour;
    /// The surface colour pass's RGB and hit per pixel (made with colour).
    std::optional<host::FloatTarget> surface_colour;
    /// The colour stroke pass's RGB ink per pixel, 1 where no stroke passed (made with colour).
    std::optional<host::FloatTarget> colour_ink;
};

} // namespace hf::render::gpu_passes
