#pragma once
// Per-tile tapes (docs/tape.md, "Per-tile tapes"): the model's tape simplified over the box that
// the rays of each tile of a window can reach, so that a tile's rays evaluate only the parts of
// the model that can decide a sign there. Built on the host, coarse tiles first (their tapes are
// what the fine tiles simplify), identical tapes kept once.

#include <cstdint>
#include <vector>

#include "hf2glsl/tape/tape.hpp"
#include "host/render/camera.hpp"
#include "host/render/image_region.hpp"

namespace hf::render {

/// The tapes of one window's tiles.
struct TileTapes {
    /// Side of a tile in pixels; tile (tx, ty) covers the window's pixels
    /// [tx * tile_size, (tx + 1) * tile_size) x [ty * tile_size, (ty + 1) * tile_size).
    int tile_size = 0;
    int tiles_x = 0;
    int tiles_y = 0;
    /// The distinct tapes; tapes[0] is the whole tape (normals, colours, and the tiles where
    /// nothing could be left out).
    std::vector<tape::Tape> tapes;
    /// Per tile, row by row: its index in `tapes`.
    std::vector<std::uint32_t> tape_of_tile;

    /// Instructions of the tile's tapes, summed over the tiles (a tape shared by many tiles
    /// counts for each), for the statistics.
    std::size_t instructions_over_tiles() const;
};

/// Settings of build_tile_tapes.
struct TileTapeSettings {
    /// Side of the fine tiles in pixels.
    int tile_size = 16;
    /// Fine tiles per coarse tile along each axis (the coarse tapes are simplified first).
    int coarse_factor = 4;
    /// Every box is widened by this on each side (model units): the marching's boxes reach
    /// beyond the rays by its own pad (MarchSettings::pad), which this must cover.
    double pad = 0.0;
    /// A simplified tape is kept only where it has at most (1 - min_saving) times the
    /// instructions of the tape it was simplified from; elsewhere the tile gets that tape (0:
    /// every shorter tape is kept).
    double min_saving = 0.0;
    /// Threads that simplify (at least 1).
    int threads = 1;
};

/// The tapes of the tiles of `window` (pixels of the image `camera` renders): each tile's tape
/// has the whole tape's sign (>= 0 and not failed, against the rest) at every point of the box
/// around the tile's rays through the bbox (widened by `settings.pad`), so the marching finds
/// the same hits with it.
TileTapes build_tile_tapes(const tape::Tape& tape, const Camera& camera, const ImageRegion& window,
                           const TileTapeSettings& settings);

} // namespace hf::render
