#include "host/cpu_reference/tile_focus.hpp"

#include <algorithm>
#include <cmath>

namespace hf::render {

namespace {

/// The box of a tile's rays is widened by D / 2^16: more than the marching's own pad
/// (k_box_pad_log2), as the GPU's tile tapes are.
constexpr double k_tile_pad = 0x1p-16;

/// A tile tape that leaves out less than an eighth of the tape it was simplified from costs
/// its memory and the evaluators' set-up for little: the tile takes the longer tape.
constexpr double k_min_saving = 0.125;

int floor_to(int value, int step) { return value / step * step; }
int ceil_to(int value, int step) { return (value + step - 1) / step * step; }

} // namespace

TileFocus::TileFocus(const tape::Tape& tape, const Camera& camera, const ImageRegion& window,
                     int threads) {
    // Block centres of the window's last, partial blocks lie up to half a block (4 pixels)
    // beyond its edges.
    constexpr int k_reach = 8;
    grid_.x = floor_to(window.x, k_tile_size);
    grid_.y = floor_to(window.y, k_tile_size);
    grid_.width = ceil_to(window.right() + k_reach, k_tile_size) - grid_.x;
    grid_.height = ceil_to(window.bottom() + k_reach, k_tile_size) - grid_.y;
    TileTapeSettings settings;
    settings.tile_size = k_tile_size;
    settings.pad = camera.diagonal_ * k_tile_pad;
    settings.min_saving = k_min_saving;
    settings.threads = std::max(threads, 1);
    tapes_ = build_tile_tapes(tape, camera, grid_, settings);
}

void TileFocus::focus(hf::Evaluator& f, double px, double py) const {
    if (!has_tiles()) {
        return;
    }
    const double tx = std::floor((px - grid_.x) / k_tile_size);
    const double ty = std::floor((py - grid_.y) / k_tile_size);
    std::uint32_t index = 0;
    if (tx >= 0 && ty >= 0 && tx < tapes_.tiles_x && ty < tapes_.tiles_y) {
        index = tapes_.tape_of_tile[static_cast<std::size_t>(ty) *
                                        static_cast<std::size_t>(tapes_.tiles_x) +
                                    static_cast<std::size_t>(tx)];
    }
    // tapes[0] is a copy of the whole tape: the evaluator's own is the same, already set up.
    f.focus(index == 0 ? *f.tape() : tapes_.tapes[index]);
}

long long TileFocus::instructions_over_tiles() const {
    return static_cast<long long>(tapes_.instructions_over_tiles());
}

long long TileFocus::tile_count() const {
    return static_cast<long long>(tapes_.tape_of_tile.size());
}

} // namespace hf::render
