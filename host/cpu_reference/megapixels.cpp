#include "host/cpu_reference/megapixels.hpp"

#include "host/render/stroke_rules.hpp"

namespace hf::render {

int megapixel_size(Style style) { return style == Style::Dither4 ? 4 : 8; }

bool uses_megapixels(Style style) {
    return style == Style::Dither8 || style == Style::Dither4 || style == Style::Random ||
           style == Style::Strokes;
}

int megapixel_count(int pixels, int n) { return (pixels + n - 1) / n; }

MegaPixel shade_megapixel(hf::Evaluator& f, const RenderSetup& setup, int n, int bx, int by) {
    double half = 0.5 * static_cast<double>(n);
    RaySample centre =
        trace_ray(f, setup, static_cast<double>(n * bx) + half, static_cast<double>(n * by) + half);
    MegaPixel block;
    block.steps = centre.steps;
    if (!centre.hit || centre.cut) {
        return block;
    }
    block.has_centre = true;
    block.e = centre.e;
    block.direction = stroke_direction(centre.v, centre.n, setup.camera_.right_, setup.camera_.up_);
    return block;
}

} // namespace hf::render
