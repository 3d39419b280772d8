#include "host/render/colour.hpp"

#include <algorithm>
#include <cmath>

#include "hf2glsl/checked_program.hpp"

namespace hf::render {

bool model_has_colour(const CompileResult& model) {
    if (!model.ok || !model.program) {
        return false;
    }
    const CheckedProgram& program = *model.program;
    return program.program.objects[static_cast<std::size_t>(program.main_object)].has_s;
}

glm::dvec3 surface_colour(std::span<const double> s) {
    glm::dvec3 colour(0.0);
    for (std::size_t k = 0; k < 3 && k < s.size(); ++k) {
        colour[static_cast<int>(k)] = std::isnan(s[k]) ? 0.0 : std::clamp(s[k], 0.0, 1.0);
    }
    return colour;
}

glm::dvec3 pixel_colour(Style style, int grey, const glm::dvec3& colour) {
    const double light = std::clamp(grey, 0, 255) / 255.0;
    if (grey_style(style) == Style::Shaded) {
        return light * colour;
    }
    const glm::dvec3 ink = k_ink_shade * colour;
    return ink + light * (glm::dvec3(1.0) - ink);
}

std::uint8_t colour_byte(double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

} // namespace hf::render
