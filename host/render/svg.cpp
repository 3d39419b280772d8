#include "host/render/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string_view>

#include <glm/geometric.hpp>

#include "host/cpu_reference/styles.hpp"
#include "host/render/brush.hpp"
#include "host/render/colour.hpp"
#include "host/render/line_paths.hpp"
#include "host/render/path_order.hpp"
#include "host/render/pencil_colour.hpp"
#include "host/render/png_rows.hpp"

namespace hf::render {

namespace {

/// A coordinate with at most 3 decimals and no trailing zeros ("12", "3.5").
std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", value);
    std::string out = text;
    out.erase(out.find_last_not_of('0') + 1);
    if (out.back() == '.') {
        out.pop_back();
    }
    return out == "-0" ? "0" : out;
}

/// `bytes` in base64 (RFC 4648, padded with '=').
std::string base64(std::string_view bytes) {
    static constexpr char k_digits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t k = 0; k < bytes.size(); k += 3) {
        const std::size_t left = bytes.size() - k;
        std::uint32_t word = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])) << 16;
        if (left > 1) {
            word |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k + 1])) << 8;
        }
        if (left > 2) {
            word |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k + 2]));
        }
        out += k_digits[(word >> 18) & 63u];
        out += k_digits[(word >> 12) & 63u];
        out += left > 1 ? k_digits[(word >> 6) & 63u] : '=';
        out += left > 2 ? k_digits[word & 63u] : '=';
    }
    return out;
}

/// The picture (RGB rows) as an SVG <image> of an embedded PNG; empty when encoding fails.
std::string picture_image(int width, int height, std::span<const std::uint8_t> picture) {
    std::string png;
    std::string error;
    std::unique_ptr<PngRowWriter> writer = PngRowWriter::start(
        width, height,
        [&png](std::string_view bytes, std::string&) {
            png += bytes;
            return true;
        },
        error, 3);
    if (!writer || !writer->write_rows(picture, error) || !writer->finish(error)) {
        return "";
    }
    return "<image xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" + std::to_string(width) +
           "\" height=\"" + std::to_string(height) + "\" xlink:href=\"data:image/png;base64," +
           base64(png) + "\"/>\n";
}

/// Points per side of a brush stroke's outline.
constexpr int k_brush_outline_points = 16;

/// "rgb(r,g,b)" of an RGB colour 0..1.
std::string rgb_text(const glm::dvec3& rgb) {
    return "rgb(" + std::to_string(colour_byte(rgb.r)) + "," + std::to_string(colour_byte(rgb.g)) +
           "," + std::to_string(colour_byte(rgb.b)) + ")";
}

/// The element of one stroke: a grey or coloured 1 px <line>, or a brush's tapered <polygon>
/// (its outline at W p(u) on both sides of the axis, k_brush_outline_points + 1 points a side,
/// filled in the ink of its full pressure).
std::string stroke_element(const StrokeSegment& stroke) {
    if (stroke.brush) {
        const glm::dvec2 axis = stroke.to - stroke.from;
        const double length = glm::length(axis);
        const glm::dvec2 across =
            length > 0.0 ? glm::dvec2(-axis.y, axis.x) / length : glm::dvec2(0.0);
        std::string points;
        for (int side = 1; side >= -1; side -= 2) {
            for (int n = 0; n <= k_brush_outline_points; ++n) {
                const int step = side > 0 ? n : k_brush_outline_points - n;
                const double u = static_cast<double>(step) / k_brush_outline_points;
                const glm::dvec2 point =
                    stroke.from + axis * u +
                    across * (side * stroke.brush->width * brush_profile(*stroke.brush, u));
                points += (points.empty() ? "" : " ") + number(point.x) + "," + number(point.y);
            }
        }
        return "<polygon stroke=\"none\" fill=\"" +
               rgb_text(stroke_rgb(stroke.pencil.value_or(glm::dvec3(0.0)),
                                   stroke_pressure(stroke.grey))) +
               "\" points=\"" + points + "\"/>\n";
    }
    std::string colour;
    if (stroke.pencil) {
        colour = rgb_text(stroke_rgb(*stroke.pencil, stroke_pressure(stroke.grey)));
    } else {
        const std::string grey = std::to_string(grey_byte(stroke.grey));
        colour = "rgb(" + grey + "," + grey + "," + grey + ")";
    }
    return "<line x1=\"" + number(stroke.from.x) + "\" y1=\"" + number(stroke.from.y) + "\" x2=\"" +
           number(stroke.to.x) + "\" y2=\"" + number(stroke.to.y) + "\" stroke=\"" + colour +
           "\"/>\n";
}

/// The pen colour of `path` over a picture in colour: the mean RGB of the picture at the line
/// pixels under its points (the colour the PNG draws that line in), black where none is inked.
std::string path_colour(const LinePath& path, int width, int height,
                        const std::vector<std::uint8_t>& line_ink,
                        std::span<const std::uint8_t> picture) {
    glm::dvec3 sum(0.0);
    int count = 0;
    for (const glm::dvec2& point : path.points) {
        const int x = std::clamp(static_cast<int>(std::floor(point.x)), 0, width - 1);
        const int y = std::clamp(static_cast<int>(std::floor(point.y)), 0, height - 1);
        const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                               static_cast<std::size_t>(x);
        if (at < line_ink.size() && line_ink[at] != 0 && 3 * at + 2 < picture.size()) {
            sum += glm::dvec3(picture[3 * at], picture[3 * at + 1], picture[3 * at + 2]) / 255.0;
            ++count;
        }
    }
    return count > 0 ? rgb_text(sum / static_cast<double>(count)) : std::string("black");
}

} // namespace

std::string render_svg(const RenderResult& result, bool embed_picture) {
    return render_svg(result.image.width, result.image.height, result.strokes, result.line_ink,
                      result.colour, embed_picture);
}

std::string render_svg(int image_width, int image_height, const std::vector<StrokeSegment>& strokes,
                       const std::vector<std::uint8_t>& line_ink,
                       std::span<const std::uint8_t> picture, bool embed_picture) {
    const std::string width = std::to_string(image_width);
    const std::string height = std::to_string(image_height);
    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                      width + "\" height=\"" + height + "\" viewBox=\"0 0 " + width + " " + height +
                      "\">\n";
    svg += "<rect width=\"" + width + "\" height=\"" + height + "\" fill=\"white\"/>\n";
    if (embed_picture && !picture.empty()) {
        svg += picture_image(image_width, image_height, picture);
    }
    svg += "<g stroke-width=\"1\" fill=\"none\">\n";
    for (const StrokeSegment& stroke : strokes) {
        svg += stroke_element(stroke);
    }
    svg += "</g>\n";
    std::vector<LinePath> paths = trace_line_paths(line_ink, image_width, image_height);
    order_paths(paths);
    svg += "<g stroke=\"black\" fill=\"none\" stroke-linecap=\"round\" "
           "stroke-linejoin=\"round\">\n";
    for (const LinePath& path : paths) {
        svg += "<polyline ";
        if (!picture.empty()) {
            svg += "stroke=\"" + path_colour(path, image_width, image_height, line_ink, picture) +
                   "\" ";
        }
        svg += "stroke-width=\"" + number(path.width) + "\" points=\"";
        for (std::size_t k = 0; k < path.points.size(); ++k) {
            svg += (k == 0 ? "" : " ") + number(path.points[k].x) + "," + number(path.points[k].y);
        }
        if (path.points.size() == 1) {
            // A dot: a zero-length segment, which the round caps draw.
            svg += " " + number(path.points[0].x) + "," + number(path.points[0].y);
        }
        svg += "\"/>\n";
    }
    svg += "</g>\n</svg>\n";
    return svg;
}

} // namespace hf::render
