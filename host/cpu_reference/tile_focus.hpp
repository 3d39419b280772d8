#pragma once
// The CPU passes' per-tile tapes (docs/tape.md, "The CPU renderer on the tape"): the model's
// tape simplified over the rays of each 16-pixel tile of the image grid (build_tile_tapes), on
// which the marching of a ray of the tile evaluates the field's sign.

#include <memory>

#include "hf2glsl/evaluator.hpp"
#include "host/render/camera.hpp"
#include "host/render/image_region.hpp"
#include "host/render/tile_tapes.hpp"

namespace hf::render {

/// The tile tapes over one window, or none (the evaluator walks the tree, or the marching reads
/// the field's values: Lipschitz).
class TileFocus {
  public:
    /// Side of the tiles in pixels, on the image's grid.
    static constexpr int k_tile_size = 16;

    /// No tiles: focus() leaves every evaluator on the whole field.
    TileFocus() = default;

    /// The tiles of the image grid that hold a pixel of `window` or a point up to 8 pixels
    /// beyond its right and bottom edges (the centre rays of its last blocks), each with the
    /// tape of `tape` simplified over the box of its rays through the bbox.
    TileFocus(const tape::Tape& tape, const Camera& camera, const ImageRegion& window, int threads);

    /// Focuses `f` (on `tape`, Evaluator::use_tape) on the tape of the tile that holds the image
    /// point (px, py), or on the whole tape outside the tiles.
    void focus(hf::Evaluator& f, double px, double py) const;

    /// Whether there are tiles.
    bool has_tiles() const { return grid_.width > 0; }

    /// The tiles' tapes' instructions summed over the tiles, and the tiles.
    long long instructions_over_tiles() const;
    long long tile_count() const;

  private:
    /// Pixels of the tiles: x and y multiples of k_tile_size.
    ImageRegion grid_;
    TileTapes tapes_;
};

} // namespace hf::render
