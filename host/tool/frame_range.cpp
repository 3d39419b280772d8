#include "host/tool/frame_range.hpp"

namespace hf::tool {

namespace {

/// More digits than any frame number has (--turntable takes at most 1000): no overflow.
constexpr std::size_t k_max_digits = 9;

/// Sets `frame` to the whole of `text` as a frame number: decimal digits only, no sign, no
/// spaces. Returns false when `text` is not one.
bool parse_frame(const std::string& text, int& frame) {
    if (text.empty() || text.size() > k_max_digits ||
        text.find_first_not_of("0123456789") != std::string::npos) {
        return false;
    }
    frame = std::stoi(text);
    return true;
}

} // namespace

std::optional<FrameRange> parse_frame_range(const std::string& text, int total,
                                            std::string& error) {
    if (text.empty()) {
        return FrameRange{0, total > 0 ? total - 1 : 0, total > 0 ? total : 1};
    }
    if (total <= 0) {
        error = "--frames needs --turntable N (it picks frames of a turntable)";
        return std::nullopt;
    }
    const std::size_t dash = text.find('-');
    int first = 0;
    int last = 0;
    const std::string quoted = "bad --frames '" + text + "': ";
    if (dash == std::string::npos || !parse_frame(text.substr(0, dash), first) ||
        !parse_frame(text.substr(dash + 1), last)) {
        error = quoted + "expected FIRST-LAST, frame numbers counted from 0 as in the file "
                         "names (e.g. 0-9)";
        return std::nullopt;
    }
    if (first > last) {
        error = quoted + "the first frame comes after the last";
        return std::nullopt;
    }
    if (last >= total) {
        error = quoted + "--turntable " + std::to_string(total) + " has frames 0 to " +
                std::to_string(total - 1);
        return std::nullopt;
    }
    return FrameRange{first, last, total};
}

} // namespace hf::tool
