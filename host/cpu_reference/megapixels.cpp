#include "host/cpu_reference/megapixels.hpp"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "host/render/hash.hpp"
#include "host/render/stroke_rules.hpp"

namespace hf::render {

int megapixel_size(Style style) { return style == Style::Dither4 ? 4 : 8; }

bool uses_megapixels(Style style) {
    return style == Style::Dither8 || style == Style::Dither4 || style == Style::Random ||
           style == Style::Strokes;
}

int megapixel_count(int pixels, int n) { return (pixels + n - 1) / n; }

void surface_anchor(const RenderSetup& setup, const glm::dvec3& p, glm::dvec2 point,
                    MegaPixel& block) {
    const Camera& camera = setup.camera_;
    const glm::dvec3 phase(k_cell_phase[0], k_cell_phase[1], k_cell_phase[2]);
    glm::dvec3 cell = glm::floor((p - camera.box_min_) / setup.cell_size_ + phase);
    glm::ivec3 c = glm::ivec3(cell);
    block.has_key = true;
    block.key = hash(static_cast<std::uint32_t>(c.x), static_cast<std::uint32_t>(c.y),
                     static_cast<std::uint32_t>(c.z)) >>
                8u;
    glm::dvec3 centre = camera.box_min_ + (cell - phase + 0.5) * setup.cell_size_;
    block.anchor = glm::clamp(camera.image_point(centre) - point, -k_anchor_reach, k_anchor_reach);
}

MegaPixel shade_megapixel(hf::Evaluator& f, const RenderSetup& setup, int n, int bx, int by) {
    double half = 0.5 * static_cast<double>(n);
    const glm::dvec2 point(static_cast<double>(n * bx) + half, static_cast<double>(n * by) + half);
    RaySample centre = trace_ray(f, setup, point.x, point.y);
    MegaPixel block;
    block.steps = centre.steps;
    if (!centre.hit || centre.cut) {
        return block;
    }
    block.has_centre = true;
    block.e = centre.e;
    const RenderOptions& options = setup.options_;
    block.direction =
        options.stroke_direction == StrokeDirection::Form
            ? form_direction(centre.v, centre.n, setup.camera_.right_, setup.camera_.up_)
            : stroke_direction(centre.v, centre.n, setup.camera_.right_, setup.camera_.up_);
    if (options.stroke_anchor == StrokeAnchor::Surface) {
        surface_anchor(setup, centre.p, point, block);
    }
    return block;
}

} // namespace hf::render
