#include "hf2glsl/model_info.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace hf {

namespace {

/// The number in the fewest significant digits that read back the same (%.17g at most).
std::string shortest(double value) {
    char text[32];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) {
            break;
        }
    }
    return text;
}

} // namespace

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
    double largest = 0;
    for (std::size_t axis = 0; axis < 3; ++axis) {
        for (const double coordinate : {box.min[axis], box.max[axis]}) {
            if (std::abs(coordinate) > k_bbox_max_coordinate) {
                error = "the bounding box coordinate " + shortest(coordinate) +
                        " is beyond +-1e15 (the GPU computes in single precision)";
                return std::nullopt;
            }
            largest = std::max(largest, std::abs(coordinate));
        }
    }
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const char name = "xyz"[axis];
        const double side = box.max[axis] - box.min[axis];
        if (!(side > 0)) {
            error = std::string("the bounding box is empty or inverted along ") + name;
            return std::nullopt;
        }
        if (side < k_bbox_min_side || side < k_bbox_min_relative_side * largest) {
            error = std::string("the bounding box is too thin along ") + name + " (" +
                    shortest(side) +
                    "): single precision needs a side of at least 1e-15 and at least 1e-6 of "
                    "the largest coordinate";
            return std::nullopt;
        }
    }
    return box;
}

} // namespace hf
