#pragma once
// Pixel masks written as text rows, for the tests of code that reads masks.

#include <cstdint>
#include <string>
#include <vector>

namespace hf::render {

/// The row-major mask of `rows`: 1 for '#', 0 for any other character.
inline std::vector<std::uint8_t> text_mask(const std::vector<std::string>& rows) {
    std::vector<std::uint8_t> out;
    for (const std::string& row : rows) {
        for (char c : row) {
            out.push_back(c == '#' ? 1 : 0);
        }
    }
    return out;
}

} // namespace hf::render
