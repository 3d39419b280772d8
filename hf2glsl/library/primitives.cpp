// LIBRARY.md section 2: primitives. Twins: glsl/library/<family>.glsl (file named in each row),
// shared pieces in glsl/library/point.glsl, axis_shapes.glsl and bernstein.glsl.

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"

namespace hf {
namespace {

using glm::dvec3;
using library::Args;
using library::k_center;
using library::k_n_at_least;
using library::k_n_elements;
using library::k_point;
using library::k_real;
using library::point;

// Shared formulas of the axis-aligned families (twin: axis_shapes.glsl). `axial` is the
// coordinate along the axis, `u` and `v` the two others, all relative to the centre.

double cylinder_value(double u, double v, double r) { return r * r - u * u - v * v; }

double ell_cyl_value(double u, double v, double a, double b) {
    if (std::abs(a) < k_eps || std::abs(b) < k_eps) {
        return k_sentinel;
    }
    const double su = u / a;
    const double sv = v / b;
    return 1.0 - su * su - sv * sv;
}

double ell_cone_value(double axial, double u, double v, double a, double b, EvalStatus& status) {
    const double su = ops::divide(u, a, status);
    const double sv = ops::divide(v, b, status);
    return axial * axial - su * su - sv * sv;
}

double torus_value(double axial, double u, double v, double ring, double tube) {
    return tube * tube - axial * axial - u * u - v * v - ring * ring +
           2.0 * ring * std::sqrt(u * u + v * v);
}

double eval_sphere(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return r * r - glm::dot(d, d);
}

double eval_ellipsoid(Args args, EvalStatus&) {
    const double a = args[2].real;
    const double b = args[3].real;
    const double c = args[4].real;
    if (std::abs(a) < k_eps || std::abs(b) < k_eps || std::abs(c) < k_eps) {
        return k_sentinel;
    }
    const dvec3 s = (point(args[0]) - point(args[1])) / dvec3(a, b, c);
    return 1.0 - glm::dot(s, s);
}

double eval_cylinder_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cylinder_value(d.y, d.z, args[2].real);
}

double eval_cylinder_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cylinder_value(d.x, d.z, args[2].real);
}

double eval_cylinder_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cylinder_value(d.x, d.y, args[2].real);
}

double eval_ell_cyl_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cyl_value(d.y, d.z, args[2].real, args[3].real);
}

double eval_ell_cyl_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cyl_value(d.x, d.z, args[2].real, args[3].real);
}

double eval_ell_cyl_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cyl_value(d.x, d.y, args[2].real, args[3].real);
}

double eval_cone_x(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return ell_cone_value(d.x, d.y, d.z, r, r, status);
}

double eval_cone_y(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return ell_cone_value(d.y, d.x, d.z, r, r, status);
}

double eval_cone_z(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return ell_cone_value(d.z, d.x, d.y, r, r, status);
}

double eval_ell_cone_x(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cone_value(d.x, d.y, d.z, args[2].real, args[3].real, status);
}

double eval_ell_cone_y(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cone_value(d.y, d.x, d.z, args[2].real, args[3].real, status);
}

double eval_ell_cone_z(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cone_value(d.z, d.x, d.y, args[2].real, args[3].real, status);
}

double eval_torus_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_value(d.x, d.y, d.z, args[2].real, args[3].real);
}

double eval_torus_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_value(d.y, d.x, d.z, args[2].real, args[3].real);
}

double eval_torus_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_value(d.z, d.x, d.y, args[2].real, args[3].real);
}

/// `vertex` is the minimum corner; negative edge lengths give the sentinel.
double eval_block(Args args, EvalStatus&) {
    const dvec3 edges(args[2].real, args[3].real, args[4].real);
    if (edges.x < 0.0 || edges.y < 0.0 || edges.z < 0.0) {
        return k_sentinel;
    }
    const dvec3 p = point(args[0]);
    const dvec3 vertex = point(args[1]);
    const dvec3 t = (p - vertex) * (vertex + edges - p);
    return ops::set_intersection(ops::set_intersection(t.x, t.y), t.z);
}

/// 1 - (u + v)^(s2/s1) - w with u = |d1/a|^(2/s2), v = |d2/b|^(2/s2), w = |d3/c|^(2/s1). The
/// first power is computed as m^(2/s1) (1 + (min/m)^(2/s2))^(s2/s1), m = max(|d1/a|, |d2/b|):
/// the same value, but u and v cannot overflow a float for small s2 (the GLSL twin).
double eval_superell(Args args, EvalStatus&) {
    const double a = args[2].real;
    const double b = args[3].real;
    const double c = args[4].real;
    const double s1 = args[5].real;
    const double s2 = args[6].real;
    if (std::abs(a) < k_eps || std::abs(b) < k_eps || std::abs(c) < k_eps || std::abs(s1) < k_eps ||
        std::abs(s2) < k_eps) {
        return k_sentinel;
    }
    const dvec3 s = glm::abs((point(args[0]) - point(args[1])) / dvec3(a, b, c));
    const double big = std::max(s.x, s.y);
    const double xy =
        big == 0.0 ? 0.0
                   : std::pow(big, 2.0 / s1) *
                         std::pow(1.0 + std::pow(std::min(s.x, s.y) / big, 2.0 / s2), s2 / s1);
    const double w = std::pow(s.z, 2.0 / s1);
    return 1.0 - xy - w;
}

/// Centre i of an N-element primitive: (x0[i], y0[i], z0[i]).
dvec3 element_center(Args args, int i) {
    return {args[1].data[i], args[2].data[i], args[3].data[i]};
}

double eval_blobby(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double* a = args[4].data;
    const double* b = args[5].data;
    double sum = 0.0;
    for (int i = 0; i < args[1].length; ++i) {
        const dvec3 d = p - element_center(args, i);
        sum += b[i] * std::exp(-a[i] * glm::dot(d, d));
    }
    return sum - args[6].real;
}

double eval_metaball(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double* b = args[4].data;
    const double* d = args[5].data;
    double sum = 0.0;
    for (int i = 0; i < args[1].length; ++i) {
        if (d[i] > 0.0) {
            const double r = glm::length(p - element_center(args, i));
            const double rd = r / d[i];
            if (r <= d[i] / 3.0) {
                sum += b[i] * (1.0 - 3.0 * rd * rd);
            } else if (r < d[i]) {
                sum += 1.5 * b[i] * (1.0 - rd) * (1.0 - rd);
            }
        }
    }
    return sum - args[6].real;
}

/// An element with d = 0 contributes nothing (the reference divides 0 by 0 at its centre).
double eval_soft(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double* d = args[4].data;
    double sum = 0.0;
    for (int i = 0; i < args[1].length; ++i) {
        const dvec3 delta = p - element_center(args, i);
        const double r2 = glm::dot(delta, delta);
        if (d[i] > 0.0 && std::sqrt(r2) <= d[i]) {
            const double d2 = d[i] * d[i];
            const double q = r2 / d2;
            sum += 1.0 - 22.0 * q / 9.0 + 17.0 * q * q / 9.0 - 4.0 * q * q * q / 9.0;
        }
    }
    return sum - args[5].real;
}

/// Gardner's solid noise at the raw point (no centre).
double eval_noise_g(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double amp = args[1].real;
    const double freq = args[2].real;
    const double phase = args[3].real;
    const dvec3 s = glm::sin(freq * p);
    const double amp2 = amp / 1.17;
    const double gx = amp * s.x + amp2 * std::sin(freq * p.x / 1.35 + phase * s.z);
    const double gy = amp * s.y + amp2 * std::sin(freq * p.y / 1.35 + phase * s.x);
    const double gz = amp * s.z + amp2 * std::sin(freq * p.z / 1.35 + phase * s.y);
    return gx * gy * gz;
}

/// C(deg, i) (1 - t)^(deg - i) t^i for whole 0 <= i <= deg, without pow: t may lie outside
/// [0, 1]. Twin: bernstein.glsl.
double bernstein(int i, int deg, double t) {
    double value = 1.0;
    for (int q = 1; q <= i; ++q) {
        value *= static_cast<double>(deg - i + q) / q * t;
    }
    for (int q = 0; q < deg - i; ++q) {
        value *= 1.0 - t;
    }
    return value;
}

/// l, m, n are the numbers of control values per axis (truncated toward 0); w must hold l*m*n.
double eval_bezier_volume(Args args, EvalStatus& status) {
    const double* bbox = args[4].data;
    const double* w = args[5].data;
    const int w_length = args[5].length;
    const double l = args[1].real;
    const double m = args[2].real;
    const double n = args[3].real;
    const double count_l = l >= 1.0 ? std::trunc(l) : 0.0;
    const double count_m = m >= 1.0 ? std::trunc(m) : 0.0;
    const double count_n = n >= 1.0 ? std::trunc(n) : 0.0;
    if (count_l * count_m * count_n > w_length) {
        status.fail("hfBezierVolume: weights array shorter than l*m*n");
        return 0.0;
    }
    const int size_l = static_cast<int>(std::min(count_l, static_cast<double>(w_length)));
    const int size_m = static_cast<int>(std::min(count_m, static_cast<double>(w_length)));
    const int size_n = static_cast<int>(std::min(count_n, static_cast<double>(w_length)));
    const dvec3 p = point(args[0]);
    const double u = ops::divide(p.x - bbox[0], bbox[3] - bbox[0], status);
    const double v = ops::divide(p.y - bbox[1], bbox[4] - bbox[1], status);
    const double t = ops::divide(p.z - bbox[2], bbox[5] - bbox[2], status);
    double value = 0.0;
    for (int i = 0; i < size_l; ++i) {
        const double bu = bernstein(i, size_l - 1, u);
        for (int j = 0; j < size_m; ++j) {
            const double bt = bernstein(j, size_m - 1, t);
            const int row = (i * size_m + j) * size_n;
            for (int k = 0; k < size_n; ++k) {
                value += bu * bt * bernstein(k, size_n - 1, v) * w[row + k];
            }
        }
    }
    const double cx = (bbox[3] - p.x) * (p.x - bbox[0]);
    const double cy = (bbox[4] - p.y) * (p.y - bbox[1]);
    const double cz = (bbox[5] - p.z) * (p.z - bbox[2]);
    const double cube = ops::set_intersection(ops::set_intersection(cx, cy), cz);
    return ops::set_intersection(cube, value);
}

constexpr ParamSpec k_center_r[] = {k_point, k_center, k_real};
constexpr ParamSpec k_center_rr[] = {k_point, k_center, k_real, k_real};
constexpr ParamSpec k_center_rrr[] = {k_point, k_center, k_real, k_real, k_real};
constexpr ParamSpec k_center_5r[] = {k_point, k_center, k_real, k_real, k_real, k_real, k_real};
constexpr ParamSpec k_elements_5[] = {k_point,      k_n_elements, k_n_at_least, k_n_at_least,
                                      k_n_at_least, k_n_at_least, k_real};
constexpr ParamSpec k_elements_4[] = {k_point,      k_n_elements, k_n_at_least,
                                      k_n_at_least, k_n_at_least, k_real};
constexpr ParamSpec k_noise[] = {k_point, k_real, k_real, k_real};
constexpr ParamSpec k_bezier[] = {k_point,
                                  k_real,
                                  k_real,
                                  k_real,
                                  {ArgKind::Array, {.extra = 6}},
                                  {ArgKind::Array, {.any = true}}};

constexpr BuiltinGroup k_group = BuiltinGroup::Primitive;
constexpr std::string_view k_axis = "point.glsl,axis_shapes.glsl";

constexpr Builtin k_rows[] = {
    {"hfsphere", "hfSphere", k_group, k_center_r, eval_sphere, "hf_sphere", "sphere.glsl",
     "point.glsl"},
    {"hfellipsoid", "hfEllipsoid", k_group, k_center_rrr, eval_ellipsoid, "hf_ellipsoid",
     "ellipsoid.glsl", "point.glsl"},
    {"hfcylinderx", "hfCylinderX", k_group, k_center_r, eval_cylinder_x, "hf_cylinderx",
     "cylinder_x.glsl", k_axis},
    {"hfcylindery", "hfCylinderY", k_group, k_center_r, eval_cylinder_y, "hf_cylindery",
     "cylinder_y.glsl", k_axis},
    {"hfcylinderz", "hfCylinderZ", k_group, k_center_r, eval_cylinder_z, "hf_cylinderz",
     "cylinder_z.glsl", k_axis},
    {"hfellcylx", "hfEllCylX", k_group, k_center_rr, eval_ell_cyl_x, "hf_ellcylx", "ell_cyl_x.glsl",
     k_axis},
    {"hfellcyly", "hfEllCylY", k_group, k_center_rr, eval_ell_cyl_y, "hf_ellcyly", "ell_cyl_y.glsl",
     k_axis},
    {"hfellcylz", "hfEllCylZ", k_group, k_center_rr, eval_ell_cyl_z, "hf_ellcylz", "ell_cyl_z.glsl",
     k_axis},
    {"hfconex", "hfConeX", k_group, k_center_r, eval_cone_x, "hf_conex", "cone_x.glsl", k_axis},
    {"hfconey", "hfConeY", k_group, k_center_r, eval_cone_y, "hf_coney", "cone_y.glsl", k_axis},
    {"hfconez", "hfConeZ", k_group, k_center_r, eval_cone_z, "hf_conez", "cone_z.glsl", k_axis},
    {"hfellconex", "hfEllConeX", k_group, k_center_rr, eval_ell_cone_x, "hf_ellconex",
     "ell_cone_x.glsl", k_axis},
    {"hfellconey", "hfEllConeY", k_group, k_center_rr, eval_ell_cone_y, "hf_ellconey",
     "ell_cone_y.glsl", k_axis},
    {"hfellconez", "hfEllConeZ", k_group, k_center_rr, eval_ell_cone_z, "hf_ellconez",
     "ell_cone_z.glsl", k_axis},
    {"hftorusx", "hfTorusX", k_group, k_center_rr, eval_torus_x, "hf_torusx", "torus_x.glsl",
     k_axis},
    {"hftorusy", "hfTorusY", k_group, k_center_rr, eval_torus_y, "hf_torusy", "torus_y.glsl",
     k_axis},
    {"hftorusz", "hfTorusZ", k_group, k_center_rr, eval_torus_z, "hf_torusz", "torus_z.glsl",
     k_axis},
    {"hfblock", "hfBlock", k_group, k_center_rrr, eval_block, "hf_block", "block.glsl",
     "point.glsl"},
    {"hfsuperell", "hfSuperell", k_group, k_center_5r, eval_superell, "hf_superell",
     "superell.glsl", "point.glsl"},
    {"hfblobby", "hfBlobby", k_group, k_elements_5, eval_blobby, "hf_blobby", "blobby.glsl",
     "point.glsl"},
    {"hfmetaball", "hfMetaball", k_group, k_elements_5, eval_metaball, "hf_metaball",
     "metaball.glsl", "point.glsl"},
    {"hfsoft", "hfSoft", k_group, k_elements_4, eval_soft, "hf_soft", "soft.glsl", "point.glsl"},
    {"hfnoiseg", "hfNoiseG", k_group, k_noise, eval_noise_g, "hf_noiseg", "noise_g.glsl",
     "point.glsl"},
    {"hfbeziervolume", "hfBezierVolume", k_group, k_bezier, eval_bezier_volume, "hf_beziervolume",
     "bezier_volume.glsl", "point.glsl,bernstein.glsl"},
};

} // namespace

std::span<const Builtin> primitive_builtins() { return k_rows; }

} // namespace hf
