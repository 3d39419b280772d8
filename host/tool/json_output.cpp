#include "host/tool/json_output.hpp"

#include <cmath>

namespace hf::tool {

Json json_number(double value, int digits) {
    if (!std::isfinite(value)) {
        return nullptr;
    }
    const double scale = std::pow(10.0, digits);
    return std::round(value * scale) / scale;
}

} // namespace hf::tool
