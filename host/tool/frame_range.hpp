#pragma once
// `--frames FIRST-LAST`: the part of a turntable that one run renders, so that a long turntable
// can be split across processes or machines. Frames are counted from 0, as the file names
// (NAME_00.png is frame 0).

#include <optional>
#include <string>

namespace hf::tool {

/// Frames first..last (both included, 0-based) of a turntable of `total` frames.
struct FrameRange {
    int first = 0;
    int last = 0;
    int total = 1;

    /// How many frames the range holds.
    int count() const { return last - first + 1; }
};

/// The frames that `--frames text` asks for of `--turntable total` (0: no turntable, one
/// picture). Empty text: every frame (0 to total - 1; frame 0 alone without a turntable).
/// Returns nullopt and sets `error` to a sentence when the text is not FIRST-LAST in decimal
/// digits, FIRST comes after LAST, LAST is not a frame of the turntable, or --frames is given
/// without --turntable.
std::optional<FrameRange> parse_frame_range(const std::string& text, int total, std::string& error);

} // namespace hf::tool
