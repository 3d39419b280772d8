#include "host/viewer/window_title.hpp"

#include <cstdio>

namespace hf::viewer {

namespace {

/// `value` printed with printf format `format` (one double).
std::string formatted(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

} // namespace

std::string window_title(const render::RenderOptions& options, const TitleStatus& status) {
    std::string title =
        "hfsketch view: " + status.model + " | " + render::style_name(options.style) + " | view " +
        formatted("%g", options.azimuth) + "," + formatted("%g", options.elevation) +
        " | threshold " + formatted("%.2f", options.threshold) + " | variation " +
        formatted("%g", options.variation) + " | seed " + std::to_string(options.seed) +
        " | stroke " + formatted("%g", options.stroke_length) + " px | direction " +
        (options.stroke_direction == render::StrokeDirection::Form
             ? "form, hatch " + formatted("%g", options.hatch_angle)
             : std::string("paper")) +
        " | anchor " +
        (options.stroke_anchor == render::StrokeAnchor::Surface ? "surface" : "screen") +
        (options.crosshatch ? " | crosshatch" : "") + " | lines " +
        (options.lines == render::Lines::Contour
             ? "contour " + formatted("%g", options.line_width) + " px, crease " +
                   formatted("%g", options.crease_angle)
             : std::string("paper")) +
        " | H: keys";
    if (status.frame_ms) {
        title += " | " + formatted("%.1f", *status.frame_ms) + " ms";
    }
    if (status.preview) {
        title += " | preview";
    }
    if (status.error) {
        title += " | error";
    }
    return title;
}

} // namespace hf::viewer
