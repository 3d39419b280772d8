#include "host/cpu_reference/edges.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/trigonometric.hpp>

namespace hf::render {

namespace {

std::size_t index_of(int x, int y, int width) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
}

/// The image of surfels the loops read (lines.frag's u_surface).
struct SurfelImage {
    const std::vector<Surfel>& surfels;
    int width;
    int height;

    bool inside(glm::ivec2 q) const { return q.x >= 0 && q.y >= 0 && q.x < width && q.y < height; }
    const Surfel& at(glm::ivec2 q) const { return surfels[index_of(q.x, q.y, width)]; }
};

/// 4-neighbour k of a pixel: +x, -x, +y, -y.
glm::ivec2 neighbour_step(int k) {
    return (k < 2) ? glm::ivec2(k == 0 ? 1 : -1, 0) : glm::ivec2(0, k == 2 ? 1 : -1);
}

/// What pixel a owns of the edges to its 4-neighbours inside the image: contour_bit(k) and
/// crease_bit(k) per neighbour k, and k_edge_crease_centre where an axis has no crease to
/// either neighbour but one through a.
int edge_flags(const SurfelImage& image, glm::ivec2 a, double cos_c) {
    const Surfel& sa = image.at(a);
    if (!sa.hit) {
        return 0;
    }
    int flags = 0;
    for (int axis = 0; axis < 2; ++axis) {
        const glm::ivec2 step = neighbour_step(2 * axis);
        const bool has_plus = image.inside(a + step);
        const bool has_minus = image.inside(a - step);
        const Surfel& plus = image.at(has_plus ? a + step : a);
        const Surfel& minus = image.at(has_minus ? a - step : a);
        const int edge_plus = has_plus ? pair_edge(sa, plus, cos_c) : 0;
        const int edge_minus = has_minus ? pair_edge(sa, minus, cos_c) : 0;
        flags |= edge_bits(2 * axis, edge_plus) | edge_bits(2 * axis + 1, edge_minus);
        if (edge_plus != k_edge_crease && edge_minus != k_edge_crease && has_plus && has_minus &&
            crease_through(sa, minus, plus, cos_c)) {
            flags |= k_edge_crease_centre;
        }
    }
    return flags;
}

/// Pixel p is on a line when it hit and some pixel a of one surface with p (p itself, or one
/// without a depth break to p) owns an edge near p: a contour whose site (the midpoint of the
/// pixel edge between a and its neighbour) is closer than w to p's centre, a crease whose site
/// is closer than w / 2, or a crease through a whose centre is closer than w / 2 + 0.5.
/// `flags` holds edge_flags of every pixel.
bool is_line_pixel(const SurfelImage& image, const std::vector<int>& flags, glm::ivec2 p,
                   double w) {
    const Surfel& sp = image.at(p);
    if (!sp.hit) {
        return false;
    }
    const int reach = static_cast<int>(std::ceil(w + 0.5));
    const double owner_r2 = (w + 0.5) * (w + 0.5);
    for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
            const glm::ivec2 a = p + glm::ivec2(dx, dy);
            const double d2 = static_cast<double>(dx * dx + dy * dy);
            if (d2 >= owner_r2 || !image.inside(a)) {
                continue;
            }
            const int owner = flags[index_of(a.x, a.y, image.width)];
            if (owner == 0) {
                continue;
            }
            bool owned =
                (owner & k_edge_crease_centre) != 0 && d2 < (0.5 * w + 0.5) * (0.5 * w + 0.5);
            for (int k = 0; k < 4; ++k) {
                const glm::dvec2 site = glm::dvec2(a) + 0.5 * glm::dvec2(neighbour_step(k));
                const glm::dvec2 offset = glm::dvec2(p) - site;
                const double s2 = glm::dot(offset, offset);
                owned = owned || ((owner & contour_bit(k)) != 0 && s2 < w * w) ||
                        ((owner & crease_bit(k)) != 0 && s2 < 0.25 * w * w);
            }
            if (owned && (d2 == 0.0 || !depth_break(sp, image.at(a), std::sqrt(d2)))) {
                return true;
            }
        }
    }
    return false;
}

} // namespace

double cos_crease(const RenderOptions& options) {
    return std::cos(glm::radians(options.crease_angle));
}

double pixel_footprint(const Camera& camera, double t) {
    return camera.perspective_
               ? t * 2.0 * camera.tan_half_fov_ / static_cast<double>(camera.height_)
               : camera.pixel_size_;
}

Surfel make_surfel(const Camera& camera, int i, int j, const glm::dvec3& n, double t) {
    Surfel s;
    s.hit = t >= 0.0;
    s.n = n;
    s.t = t;
    Ray ray = camera.ray_at(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5);
    s.p = ray.origin + ray.direction * std::max(t, 0.0);
    s.footprint = pixel_footprint(camera, std::max(t, 0.0));
    return s;
}

bool depth_break(const Surfel& a, const Surfel& b, double distance) {
    glm::dvec3 d = b.p - a.p;
    double gap = std::max(std::abs(glm::dot(d, a.n)), std::abs(glm::dot(d, b.n)));
    return gap > k_depth_break * distance * std::max(a.footprint, b.footprint);
}

int pair_edge(const Surfel& a, const Surfel& b, double cos_crease) {
    if (!a.hit) {
        return 0;
    }
    if (!b.hit) {
        return k_edge_contour;
    }
    if (depth_break(a, b, 1.0)) {
        return a.t < b.t ? k_edge_contour : 0;
    }
    return glm::dot(a.n, b.n) < cos_crease ? k_edge_crease : 0;
}

bool crease_through(const Surfel& a, const Surfel& m, const Surfel& p, double cos_crease) {
    return a.hit && m.hit && p.hit && !depth_break(a, m, 1.0) && !depth_break(a, p, 1.0) &&
           glm::dot(m.n, p.n) < cos_crease;
}

std::vector<std::uint8_t> line_mask(const std::vector<Surfel>& surfels, int width, int height,
                                    const RenderOptions& options) {
    const SurfelImage image{surfels, width, height};
    const double cos_c = cos_crease(options);
    std::vector<int> flags(surfels.size(), 0);
    for (int j = 0; j < height; ++j) {
        for (int i = 0; i < width; ++i) {
            flags[index_of(i, j, width)] = edge_flags(image, glm::ivec2(i, j), cos_c);
        }
    }
    std::vector<std::uint8_t> mask(surfels.size(), 0);
    for (int j = 0; j < height; ++j) {
        for (int i = 0; i < width; ++i) {
            mask[index_of(i, j, width)] =
                is_line_pixel(image, flags, glm::ivec2(i, j), options.line_width) ? 1 : 0;
        }
    }
    return mask;
}

} // namespace hf::render
