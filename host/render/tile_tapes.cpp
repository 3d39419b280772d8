#include "host/render/tile_tapes.hpp"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>

#include "hf2glsl/tape/simplify.hpp"
#include "host/cpu_reference/marching.hpp"

namespace hf::render {

namespace {

// Appends the bytes of `value` to `key`.
template <class T> void append(std::string& key, const T& value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    key.append(bytes, sizeof(T));
}

// A tape's instructions, field and hints as bytes: equal keys, equal tapes.
std::string tape_key(const tape::Tape& t) {
    std::string key;
    key.reserve(t.instructions.size() * 25 + 4);
    for (const tape::Instruction& in : t.instructions) {
        append(key, in.op);
        append(key, in.a);
        append(key, in.b);
        append(key, in.c);
        append(key, in.guard);
        append(key, in.constant);
    }
    append(key, t.field);
    append(key, t.hints.size());
    for (const tape::IntervalHint& hint : t.hints) {
        append(key, hint.result);
        append(key, hint.builtin);
        append(key, hint.operands.size());
        for (const tape::HintOperand& operand : hint.operands) {
            append(key, operand.reg);
            append(key, operand.constant);
        }
        for (const std::uint32_t length : hint.lengths) {
            append(key, length);
        }
    }
    return key;
}

// The distinct tapes of a build, shared by its threads.
class TapeSet {
  public:
    explicit TapeSet(const tape::Tape& whole) { add(whole); }

    std::uint32_t add(const tape::Tape& t) {
        std::string key = tape_key(t);
        const std::lock_guard<std::mutex> lock(mutex_);
        const auto [at, added] = index_.try_emplace(std::move(key), tapes_.size());
        if (added) {
            tapes_.push_back(t);
        }
        return static_cast<std::uint32_t>(at->second);
    }

    std::vector<tape::Tape> take() { return std::move(tapes_); }

  private:
    std::mutex mutex_;
    std::unordered_map<std::string, std::size_t> index_;
    std::vector<tape::Tape> tapes_;
};

} // namespace

std::size_t TileTapes::instructions_over_tiles() const {
    std::size_t total = 0;
    for (const std::uint32_t index : tape_of_tile) {
        total += tapes[index].instructions.size();
    }
    return total;
}

TileTapes build_tile_tapes(const tape::Tape& tape, const Camera& camera, const ImageRegion& window,
                           const TileTapeSettings& settings) {
    TileTapes result;
    result.tile_size = settings.tile_size;
    result.tiles_x = (window.width + settings.tile_size - 1) / settings.tile_size;
    result.tiles_y = (window.height + settings.tile_size - 1) / settings.tile_size;
    result.tape_of_tile.assign(
        static_cast<std::size_t>(result.tiles_x) * static_cast<std::size_t>(result.tiles_y), 0);
    double depth_lo = 0.0;
    double depth_hi = 0.0;
    box_depth_range(camera, depth_lo, depth_hi);

    const int factor = std::max(settings.coarse_factor, 1);
    const int coarse_x = (result.tiles_x + factor - 1) / factor;
    const int coarse_y = (result.tiles_y + factor - 1) / factor;
    TapeSet set(tape);
    // A tape shorter than the one it was simplified from by less than min_saving is not kept:
    // the tile evaluates the longer one, which has the sign over a larger box.
    const auto saves_enough = [&](const tape::Tape& shorter, const tape::Tape& longer) {
        return static_cast<double>(shorter.instructions.size()) <=
               (1.0 - settings.min_saving) * static_cast<double>(longer.instructions.size());
    };
    // The box of tiles [tx0, tx1) x [ty0, ty1), in image pixels.
    const auto box_of = [&](int tx0, int ty0, int tx1, int ty1, glm::dvec3& lo, glm::dvec3& hi) {
        const double x0 = window.x + tx0 * settings.tile_size;
        const double y0 = window.y + ty0 * settings.tile_size;
        const double x1 = window.x + std::min(tx1 * settings.tile_size, window.width);
        const double y1 = window.y + std::min(ty1 * settings.tile_size, window.height);
        return tile_box(camera, x0, y0, x1, y1, depth_lo, depth_hi, settings.pad, lo, hi);
    };
    const auto coarse_job = [&](int cy) {
        tape::Simplifier whole(tape);
        for (int cx = 0; cx < coarse_x; ++cx) {
            const int tx0 = cx * factor;
            const int ty0 = cy * factor;
            const int tx1 = std::min(tx0 + factor, result.tiles_x);
            const int ty1 = std::min(ty0 + factor, result.tiles_y);
            glm::dvec3 lo;
            glm::dvec3 hi;
            if (!box_of(tx0, ty0, tx1, ty1, lo, hi)) {
                // No ray of these tiles meets the bbox: the whole tape (never evaluated).
                continue;
            }
            const tape::Tape coarse = whole.simplify(lo, hi);
            if (!saves_enough(coarse, tape)) {
                continue;
            }
            tape::Simplifier fine(coarse);
            std::optional<std::uint32_t> coarse_index;
            for (int ty = ty0; ty < ty1; ++ty) {
                for (int tx = tx0; tx < tx1; ++tx) {
                    std::uint32_t index = 0;
                    if (box_of(tx, ty, tx + 1, ty + 1, lo, hi)) {
                        const tape::Tape& shorter = fine.simplify(lo, hi);
                        if (saves_enough(shorter, coarse)) {
                            index = set.add(shorter);
                        } else {
                            if (!coarse_index) {
                                coarse_index = set.add(coarse);
                            }
                            index = *coarse_index;
                        }
                    }
                    result.tape_of_tile[static_cast<std::size_t>(ty) *
                                            static_cast<std::size_t>(result.tiles_x) +
                                        static_cast<std::size_t>(tx)] = index;
                }
            }
        }
    };
    const int threads = std::clamp(settings.threads, 1, std::max(coarse_y, 1));
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t) {
        workers.emplace_back([&, t] {
            for (int cy = t; cy < coarse_y; cy += threads) {
                coarse_job(cy);
            }
        });
    }
    for (int cy = 0; cy < coarse_y; cy += threads) {
        coarse_job(cy);
    }
    for (std::thread& worker : workers) {
        worker.join();
    }
    result.tapes = set.take();
    return result;
}

} // namespace hf::render
