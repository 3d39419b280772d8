#include "host/render/watercolour.hpp"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/exponential.hpp>

#include "host/render/hash.hpp"

namespace hf::render {

namespace {

/// hash01 of lattice point c.
double lattice_value(const glm::ivec3& c, std::uint32_t seed) {
    return hash01(static_cast<std::uint32_t>(c.x),
                  hash(static_cast<std::uint32_t>(c.y), static_cast<std::uint32_t>(c.z), seed),
                  seed);
}

} // namespace

double wash_unit(const Camera& camera, double zoom) {
    return camera.diagonal_ /
           (std::sqrt(3.0) * static_cast<double>(std::max(camera.width_, camera.height_)) * zoom);
}

double value_noise(const glm::dvec3& q, std::uint32_t seed) {
    const glm::dvec3 f = glm::floor(q);
    const glm::ivec3 c(f);
    glm::dvec3 u = q - f;
    u = u * u * (3.0 - 2.0 * u);
    double corners[2][2][2];
    for (int z = 0; z < 2; ++z) {
        for (int y = 0; y < 2; ++y) {
            for (int x = 0; x < 2; ++x) {
                corners[z][y][x] = lattice_value(c + glm::ivec3(x, y, z), seed);
            }
        }
    }
    double planes[2];
    for (int z = 0; z < 2; ++z) {
        const double bottom = glm::mix(corners[z][0][0], corners[z][0][1], u.x);
        const double top = glm::mix(corners[z][1][0], corners[z][1][1], u.x);
        planes[z] = glm::mix(bottom, top, u.y);
    }
    return glm::mix(planes[0], planes[1], u.z);
}

double paper_texture(int i, int j, std::uint32_t seed) {
    const std::uint32_t salted = seed + k_paper_salt;
    const glm::dvec3 q((static_cast<double>(i) + 0.5) / k_paper_cell,
                       (static_cast<double>(j) + 0.5) / k_paper_cell, 0.0);
    const double grain =
        hash01(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), salted);
    return 0.6 * value_noise(q, salted) + 0.4 * grain;
}

glm::dvec3 paper_colour(double paper) {
    return glm::dvec3(k_paper_rgb[0], k_paper_rgb[1], k_paper_rgb[2]) * (0.97 + 0.03 * paper);
}

double wash_density(double light, double granulation, double blotch, double paper) {
    const double base = 0.25 + 1.1 * std::pow(std::clamp(1.0 - light, 0.0, 1.0), 1.5);
    // Pigment settles in the paper's valleys, more of it in a deeper wash.
    const double settling = 1.0 + 1.1 * (granulation - 0.5) * (0.3 + 0.7 * std::min(base, 1.0));
    return base * settling * (0.65 + 0.7 * blotch) * (0.85 + 0.3 * paper);
}

glm::dvec3 pigment_colour(const glm::dvec3& colour, double density, const glm::dvec3& paper) {
    const glm::dvec3 absorbance = -glm::log(glm::max(0.9 * colour, glm::dvec3(0.02)));
    return paper * glm::exp(-density * absorbance);
}

WashEnding wash_ending(const WashTexel& texel, const WashTexel& centre) {
    if (texel.surface.a < 0.5) {
        return WashEnding::Edge;
    }
    const glm::dvec3 change = glm::abs(glm::dvec3(texel.surface) - glm::dvec3(centre.surface));
    if (std::max({change.x, change.y, change.z}) > k_wash_tolerance) {
        return WashEnding::Edge;
    }
    return std::abs(texel.light - centre.light) > k_wash_light_step ? WashEnding::Step
                                                                    : WashEnding::None;
}

glm::dvec3 watercolour_pixel(const WashPixel& pixel, double unit, double diagonal,
                             std::uint32_t seed) {
    const double paper = paper_texture(pixel.i, pixel.j, seed);
    const double wobble =
        k_wobble_pixels * value_noise(pixel.p / (k_wobble_cell * unit), seed + k_wobble_salt);
    const double inside = pixel.boundary.x - wobble;
    if (inside <= 0.0) {
        return paper_colour(paper);
    }
    const double granulation =
        value_noise(pixel.p / (k_granulation_cell * unit), seed + k_granulation_salt);
    const double blotch = value_noise(pixel.p / (k_blotch_cell * diagonal), seed + k_blotch_salt);
    const double density =
        wash_density(pixel.light, granulation, blotch, paper) *
        (1.0 + k_wet_edge * std::exp(-std::min(inside, pixel.boundary.y) / k_wet_edge_width));
    return pigment_colour(pixel.colour, density, paper_colour(paper));
}

} // namespace hf::render
