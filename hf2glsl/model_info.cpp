#include "hf2glsl/model_info.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace hf {

std::optional<std::vector<double>> parse_number_list(const std::string& text,
                                                     std::string& error) {
    std::vector<double> numbers;
    std::string normalized = text;
    for (char& c : normalized) {
        if (c == ',') {
            c = ' ';
        }
    }
    std::istringstream stream(normalized);
    std::string item;
    while (stream >> item) {
        char* end = nullptr;
        const double value = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !std::isfinite(value)) {
            error = "'" + item + "' is not a number";
            return std::nullopt;
        }
        numbers.push_back(value);
    }
    if (numbers.empty()) {
        error = "expected a list of numbers";
        return std::nullopt;
    }
    return numbers;
}

std::optional<Bbox> parse_bbox(const std::string& text, std::string& error) {
    const auto numbers = parse_number_list(text, error);
    if (!numbers) {
        error = "the bounding box must be 1, 2, 3 or 6 numbers: " + error;
        return std::nullopt;
    }
    const std::vector<double>& v = *numbers;
    Bbox box;
    switch (v.size()) {
    case 1:
        box.min = {-v[0], -v[0], -v[0]};
        box.max = {v[0], v[0], v[0]};
        break;
    case 2:
        box.min = {v[0], v[0], v[0]};
        box.max = {v[1], v[1], v[1]};
        break;
    case 3:
        box.min = {-v[0], -v[1], -v[2]};
        box.max = {v[0], v[1], v[2]};
        break;
    case 6:
        box.min = {v[0], v[1], v[2]};
        box.max = {v[3], v[4], v[5]};
        break;
    default:
        error = "the bounding box must be 1, 2, 3 or 6 numbers, not " + std::to_string(v.size());
        return std::nullopt;
    }
    for (int axis = 0; axis < 3; ++axis) {
        if (!(box.max[static_cast<std::size_t>(axis)] > box.min[static_cast<std::size_t>(axis)])) {
            error = std::string("the bounding box is empty or inverted along ") + "xyz"[axis];
            return std::nullopt;
        }
    }
    return box;
}

} // namespace hf
