// LIBRARY.md section 4: space transformations. Each is an inverse mapping that rewrites its first
// argument (elements 1..3) and returns 1. Twins: glsl/library/<name>.glsl, shared pieces in
// glsl/library/transforms.glsl.

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"

namespace hf {
namespace {

using glm::dvec2;
using glm::dvec3;
using library::Args;
using library::k_center;
using library::k_real;
using library::k_target;
using library::point;
using library::store_point;

// Shared pieces (twin: transforms.glsl).

/// (a, b) rotated as the reference's inverse rotations do: (a cos + b sin, -a sin + b cos).
dvec2 rotate_pair(dvec2 q, double theta) {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {q.x * c + q.y * s, -q.x * s + q.y * c};
}

/// Inverse rotation about x: (Y, Z) turned by rotate_pair.
dvec3 rotate_x(dvec3 p, double theta) {
    const dvec2 r = rotate_pair({p.y, p.z}, theta);
    return {p.x, r.x, r.y};
}

/// Inverse rotation about y: (Z, X) turned by rotate_pair.
dvec3 rotate_y(dvec3 p, double theta) {
    const dvec2 r = rotate_pair({p.z, p.x}, theta);
    return {r.y, p.y, r.x};
}

/// Inverse rotation about z: (X, Y) turned by rotate_pair.
dvec3 rotate_z(dvec3 p, double theta) {
    const dvec2 r = rotate_pair({p.x, p.y}, theta);
    return {r.x, r.y, p.z};
}

/// Twist angle at `coord`: theta1 at c1, theta2 at c2, linear (and unclamped) in between.
double twist_angle(double coord, double c1, double c2, double theta1, double theta2,
                   EvalStatus& status) {
    const double t = ops::divide(coord - c1, c2 - c1, status);
    return (1.0 - t) * theta1 + t * theta2;
}

/// Taper factor at `coord`: s1 below c1, s2 above c2, linear in between; 1 where it is ~0.
double taper_scale(double coord, double c1, double c2, double s1, double s2, EvalStatus& status) {
    double s = 0.0;
    if (coord < c1) {
        s = s1;
    } else if (coord > c2) {
        s = s2;
    } else {
        const double t = ops::divide(coord - c1, c2 - c1, status);
        s = (1.0 - t) * s1 + t * s2;
    }
    return std::abs(s) < k_eps ? 1.0 : s;
}

/// e_j of the space maps: p relative to the target's region of influence.
dvec3 space_map_e(dvec3 p, dvec3 target, dvec3 delta, dvec3 b, EvalStatus& status) {
    const dvec3 scale = b * (1.0 + glm::abs(delta));
    return {ops::divide(p.x - target.x, scale.x, status),
            ops::divide(p.y - target.y, scale.y, status),
            ops::divide(p.z - target.z, scale.z, status)};
}

/// Triple k of a 3K-element array.
dvec3 triple(const ArgValue& array, int k) {
    return {array.data[3 * k], array.data[3 * k + 1], array.data[3 * k + 2]};
}

double eval_scale3d(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    store_point(args[0],
                {ops::divide(p.x, args[1].real, status), ops::divide(p.y, args[2].real, status),
                 ops::divide(p.z, args[3].real, status)});
    return 1.0;
}

double eval_shift3d(Args args, EvalStatus&) {
    store_point(args[0], point(args[0]) - dvec3(args[1].real, args[2].real, args[3].real));
    return 1.0;
}

double eval_rotate3d_x(Args args, EvalStatus&) {
    store_point(args[0], rotate_x(point(args[0]), args[1].real));
    return 1.0;
}

double eval_rotate3d_y(Args args, EvalStatus&) {
    store_point(args[0], rotate_y(point(args[0]), args[1].real));
    return 1.0;
}

double eval_rotate3d_z(Args args, EvalStatus&) {
    store_point(args[0], rotate_z(point(args[0]), args[1].real));
    return 1.0;
}

double eval_twist_x(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const double theta =
        twist_angle(p.x, args[1].real, args[2].real, args[3].real, args[4].real, status);
    store_point(args[0], rotate_x(p, theta));
    return 1.0;
}

double eval_twist_y(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const double theta =
        twist_angle(p.y, args[1].real, args[2].real, args[3].real, args[4].real, status);
    store_point(args[0], rotate_y(p, theta));
    return 1.0;
}

double eval_twist_z(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const double theta =
        twist_angle(p.z, args[1].real, args[2].real, args[3].real, args[4].real, status);
    store_point(args[0], rotate_z(p, theta));
    return 1.0;
}

double eval_stretch3d(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const dvec3 x0 = point(args[1]);
    store_point(args[0], {x0.x + ops::divide(p.x - x0.x, args[2].real, status),
                          x0.y + ops::divide(p.y - x0.y, args[3].real, status),
                          x0.z + ops::divide(p.z - x0.z, args[4].real, status)});
    return 1.0;
}

double eval_taper_x(Args args, EvalStatus& status) {
    dvec3 p = point(args[0]);
    const double s =
        taper_scale(p.x, args[1].real, args[2].real, args[3].real, args[4].real, status);
    p.y /= s;
    p.z /= s;
    store_point(args[0], p);
    return 1.0;
}

double eval_taper_y(Args args, EvalStatus& status) {
    dvec3 p = point(args[0]);
    const double s =
        taper_scale(p.y, args[1].real, args[2].real, args[3].real, args[4].real, status);
    p.z /= s;
    p.x /= s;
    store_point(args[0], p);
    return 1.0;
}

double eval_taper_z(Args args, EvalStatus& status) {
    dvec3 p = point(args[0]);
    const double s =
        taper_scale(p.z, args[1].real, args[2].real, args[3].real, args[4].real, status);
    p.x /= s;
    p.y /= s;
    store_point(args[0], p);
    return 1.0;
}

/// K = len(source) / 3 displacements, applied one after the other; cubic fall-off, cut at 1.
double eval_space_map_cubic(Args args, EvalStatus& status) {
    dvec3 p = point(args[0]);
    for (int k = 0; k < args[1].length / 3; ++k) {
        const dvec3 target = triple(args[2], k);
        const dvec3 delta = target - triple(args[1], k);
        const dvec3 e = space_map_e(p, target, delta, triple(args[3], k), status);
        const double rho = glm::length(e);
        if (rho <= 1.0) {
            p -= (1.0 - rho) * (1.0 - rho) * (1.0 - rho) / (1.0 + rho) * delta;
        }
    }
    store_point(args[0], p);
    return 1.0;
}

/// As hfSpaceMapCubic with the weight exp(-|e|^2) and no cut-off.
double eval_space_map_exp(Args args, EvalStatus& status) {
    dvec3 p = point(args[0]);
    for (int k = 0; k < args[1].length / 3; ++k) {
        const dvec3 target = triple(args[2], k);
        const dvec3 delta = target - triple(args[1], k);
        const dvec3 e = space_map_e(p, target, delta, triple(args[3], k), status);
        p -= std::exp(-glm::dot(e, e)) * delta;
    }
    store_point(args[0], p);
    return 1.0;
}

// Interval forms (docs/interval.md): the same maps applied to the box's intervals (natural
// interval extension). Twins: glsl/library/iv_<name>.glsl, shared pieces in iv_transforms.glsl.

using library::IntervalArgs;
using library::IntervalVec3;
using library::interval_point;
using library::store_interval_point;

/// rotate_pair over intervals: (a cos + b sin, -a sin + b cos).
std::pair<Interval, Interval> iv_rotate_pair(Interval a, Interval b, Interval theta) {
    const Interval c = iv::cos(theta);
    const Interval s = iv::sin(theta);
    return {iv::add(iv::mul(a, c), iv::mul(b, s)), iv::add(iv::neg(iv::mul(a, s)), iv::mul(b, c))};
}

IntervalVec3 iv_rotate_x(IntervalVec3 p, Interval theta) {
    const auto [y, z] = iv_rotate_pair(p.y, p.z, theta);
    return {p.x, y, z};
}

IntervalVec3 iv_rotate_y(IntervalVec3 p, Interval theta) {
    const auto [z, x] = iv_rotate_pair(p.z, p.x, theta);
    return {x, p.y, z};
}

IntervalVec3 iv_rotate_z(IntervalVec3 p, Interval theta) {
    const auto [x, y] = iv_rotate_pair(p.x, p.y, theta);
    return {x, y, p.z};
}

Interval iv_twist_angle(Interval coord, Interval c1, Interval c2, Interval theta1,
                        Interval theta2, IntervalStatus& status) {
    const Interval t = iv::divide(iv::sub(coord, c1), iv::sub(c2, c1), status);
    return iv::add(iv::mul(iv::sub(iv::point(1.0), t), theta1), iv::mul(t, theta2));
}

/// taper_scale over an interval coordinate. Before small values are replaced, the scale is s1
/// below c1, s2 above c2 and linear in between: a monotone function of the coordinate (a step
/// when c2 <= c1), so for single-number parameters it lies between its values at the interval's
/// ends. A scale of magnitude below EPS is 1.
Interval iv_taper_scale(Interval coord, Interval c1, Interval c2, Interval s1, Interval s2,
                        IntervalStatus& status) {
    if (!iv::is_point(c1) || !iv::is_point(c2) || !iv::is_point(s1) || !iv::is_point(s2)) {
        status.give_up();
        return iv::point(1.0);
    }
    auto at = [&](double v) {
        if (v < c1.lo) {
            return s1.lo;
        }
        if (v > c2.lo) {
            return s2.lo;
        }
        // Where c2 - c1 < EPS the points in [c1, c2] fail: any value will do.
        const double t = c2.lo - c1.lo >= k_eps ? (v - c1.lo) / (c2.lo - c1.lo) : 0.0;
        return (1.0 - t) * s1.lo + t * s2.lo;
    };
    const Interval s = iv::widen(iv::hull(iv::point(at(coord.lo)), iv::point(at(coord.hi))));
    // Values of magnitude below EPS are replaced by 1.
    Interval kept{k_inf, -k_inf};
    if (s.lo <= -k_eps) {
        kept = iv::hull(kept, {s.lo, std::min(s.hi, -k_eps)});
    }
    if (s.hi >= k_eps) {
        kept = iv::hull(kept, {std::max(s.lo, k_eps), s.hi});
    }
    if (s.lo < k_eps && s.hi > -k_eps) {
        kept = iv::hull(kept, iv::point(1.0));
    }
    return kept;
}

/// a / s for a scale s that keeps |s| >= EPS (never fails).
Interval iv_scaled(Interval a, Interval s) {
    IntervalStatus unused;
    if (s.lo < 0.0 && s.hi > 0.0) {
        // Both signs: each side of 0 on its own (s avoids (-EPS, EPS)).
        return iv::hull(iv::divide(a, {s.lo, -k_eps}, unused), iv::divide(a, {k_eps, s.hi}, unused));
    }
    return iv::divide(a, s, unused);
}

Interval iv_scale3d(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    store_interval_point(args[0], {iv::divide(p.x, args[1].real, status),
                                   iv::divide(p.y, args[2].real, status),
                                   iv::divide(p.z, args[3].real, status)});
    return iv::point(1.0);
}

Interval iv_shift3d(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 p = interval_point(args[0]);
    store_interval_point(args[0], library::sub(p, {args[1].real, args[2].real, args[3].real}));
    return iv::point(1.0);
}

Interval iv_rotate3d_x(IntervalArgs args, IntervalStatus&) {
    store_interval_point(args[0], iv_rotate_x(interval_point(args[0]), args[1].real));
    return iv::point(1.0);
}

Interval iv_rotate3d_y(IntervalArgs args, IntervalStatus&) {
    store_interval_point(args[0], iv_rotate_y(interval_point(args[0]), args[1].real));
    return iv::point(1.0);
}

Interval iv_rotate3d_z(IntervalArgs args, IntervalStatus&) {
    store_interval_point(args[0], iv_rotate_z(interval_point(args[0]), args[1].real));
    return iv::point(1.0);
}

Interval iv_twist_x(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const Interval theta = iv_twist_angle(p.x, args[1].real, args[2].real, args[3].real,
                                          args[4].real, status);
    store_interval_point(args[0], iv_rotate_x(p, theta));
    return iv::point(1.0);
}

Interval iv_twist_y(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const Interval theta = iv_twist_angle(p.y, args[1].real, args[2].real, args[3].real,
                                          args[4].real, status);
    store_interval_point(args[0], iv_rotate_y(p, theta));
    return iv::point(1.0);
}

Interval iv_twist_z(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const Interval theta = iv_twist_angle(p.z, args[1].real, args[2].real, args[3].real,
                                          args[4].real, status);
    store_interval_point(args[0], iv_rotate_z(p, theta));
    return iv::point(1.0);
}

Interval iv_stretch3d(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const IntervalVec3 x0 = interval_point(args[1]);
    store_interval_point(
        args[0], {iv::add(x0.x, iv::divide(iv::sub(p.x, x0.x), args[2].real, status)),
                  iv::add(x0.y, iv::divide(iv::sub(p.y, x0.y), args[3].real, status)),
                  iv::add(x0.z, iv::divide(iv::sub(p.z, x0.z), args[4].real, status))});
    return iv::point(1.0);
}

Interval iv_taper_x(IntervalArgs args, IntervalStatus& status) {
    IntervalVec3 p = interval_point(args[0]);
    const Interval s = iv_taper_scale(p.x, args[1].real, args[2].real, args[3].real,
                                      args[4].real, status);
    p.y = iv_scaled(p.y, s);
    p.z = iv_scaled(p.z, s);
    store_interval_point(args[0], p);
    return iv::point(1.0);
}

Interval iv_taper_y(IntervalArgs args, IntervalStatus& status) {
    IntervalVec3 p = interval_point(args[0]);
    const Interval s = iv_taper_scale(p.y, args[1].real, args[2].real, args[3].real,
                                      args[4].real, status);
    p.z = iv_scaled(p.z, s);
    p.x = iv_scaled(p.x, s);
    store_interval_point(args[0], p);
    return iv::point(1.0);
}

Interval iv_taper_z(IntervalArgs args, IntervalStatus& status) {
    IntervalVec3 p = interval_point(args[0]);
    const Interval s = iv_taper_scale(p.z, args[1].real, args[2].real, args[3].real,
                                      args[4].real, status);
    p.x = iv_scaled(p.x, s);
    p.y = iv_scaled(p.y, s);
    store_interval_point(args[0], p);
    return iv::point(1.0);
}

/// Triple k of a 3K-element interval array.
IntervalVec3 interval_triple(const IntervalArg& array, int k) {
    return {array.data[3 * k], array.data[3 * k + 1], array.data[3 * k + 2]};
}

/// The displacement weight of a space map at the intervals e, by `weight` of |e|^2 (decreasing).
template <class Weight>
Interval iv_space_map(IntervalArgs args, IntervalStatus& status, Weight weight) {
    IntervalVec3 p = interval_point(args[0]);
    for (int k = 0; k < args[1].length / 3; ++k) {
        const IntervalVec3 target = interval_triple(args[2], k);
        const IntervalVec3 delta = library::sub(target, interval_triple(args[1], k));
        const IntervalVec3 b = interval_triple(args[3], k);
        auto e = [&](Interval coord, Interval t, Interval d, Interval bj) {
            const Interval scale = iv::mul(bj, iv::add(iv::point(1.0), iv::abs(d)));
            return iv::divide(iv::sub(coord, t), scale, status);
        };
        const Interval e2 = library::sum_of_squares(
            {e(p.x, target.x, delta.x, b.x), e(p.y, target.y, delta.y, b.y),
             e(p.z, target.z, delta.z, b.z)});
        const Interval w = iv::widen({weight(e2.hi), weight(std::max(e2.lo, 0.0))});
        p = library::sub(p, {iv::mul(w, delta.x), iv::mul(w, delta.y), iv::mul(w, delta.z)});
    }
    store_interval_point(args[0], p);
    return iv::point(1.0);
}

/// (1 - rho)^3 / (1 + rho) for rho = |e| <= 1, else 0: decreasing in |e|^2.
Interval iv_space_map_cubic(IntervalArgs args, IntervalStatus& status) {
    return iv_space_map(args, status, [](double e2) {
        const double rho = std::sqrt(e2);
        return rho <= 1.0 ? (1.0 - rho) * (1.0 - rho) * (1.0 - rho) / (1.0 + rho) : 0.0;
    });
}

Interval iv_space_map_exp(IntervalArgs args, IntervalStatus& status) {
    return iv_space_map(args, status, [](double e2) { return std::exp(-e2); });
}

constexpr ParamSpec k_target_rrr[] = {k_target, k_real, k_real, k_real};
constexpr ParamSpec k_target_r[] = {k_target, k_real};
constexpr ParamSpec k_target_4r[] = {k_target, k_real, k_real, k_real, k_real};
constexpr ParamSpec k_stretch[] = {k_target, k_center, k_real, k_real, k_real};
constexpr ParamSpec k_space_map[] = {k_target,
                                     {ArgKind::Array, {.per_n = 3, .defines_n = true}},
                                     {ArgKind::Array, {.per_n = 3, .at_least = true}},
                                     {ArgKind::Array, {.per_n = 3, .at_least = true}}};

constexpr BuiltinGroup k_group = BuiltinGroup::Transformation;
constexpr std::string_view k_helpers = "transforms.glsl";

constexpr Builtin k_rows[] = {
    {"hfscale3d", "hfScale3D", k_group, k_target_rrr, eval_scale3d, "hf_scale3d", "scale3d.glsl",
     "", iv_scale3d, "iv_scale3d.glsl", "iv_transforms.glsl"},
    {"hfshift3d", "hfShift3D", k_group, k_target_rrr, eval_shift3d, "hf_shift3d", "shift3d.glsl",
     "", iv_shift3d, "iv_shift3d.glsl", "iv_transforms.glsl"},
    {"hfrotate3dx", "hfRotate3DX", k_group, k_target_r, eval_rotate3d_x, "hf_rotate3dx",
     "rotate3d_x.glsl", k_helpers, iv_rotate3d_x, "iv_rotate3d_x.glsl", "iv_transforms.glsl"},
    {"hfrotate3dy", "hfRotate3DY", k_group, k_target_r, eval_rotate3d_y, "hf_rotate3dy",
     "rotate3d_y.glsl", k_helpers, iv_rotate3d_y, "iv_rotate3d_y.glsl", "iv_transforms.glsl"},
    {"hfrotate3dz", "hfRotate3DZ", k_group, k_target_r, eval_rotate3d_z, "hf_rotate3dz",
     "rotate3d_z.glsl", k_helpers, iv_rotate3d_z, "iv_rotate3d_z.glsl", "iv_transforms.glsl"},
    {"hftwistx", "hfTwistX", k_group, k_target_4r, eval_twist_x, "hf_twistx", "twist_x.glsl",
     k_helpers, iv_twist_x, "iv_twist_x.glsl", "iv_transforms.glsl"},
    {"hftwisty", "hfTwistY", k_group, k_target_4r, eval_twist_y, "hf_twisty", "twist_y.glsl",
     k_helpers, iv_twist_y, "iv_twist_y.glsl", "iv_transforms.glsl"},
    {"hftwistz", "hfTwistZ", k_group, k_target_4r, eval_twist_z, "hf_twistz", "twist_z.glsl",
     k_helpers, iv_twist_z, "iv_twist_z.glsl", "iv_transforms.glsl"},
    {"hfstretch3d", "hfStretch3D", k_group, k_stretch, eval_stretch3d, "hf_stretch3d",
     "stretch3d.glsl", "", iv_stretch3d, "iv_stretch3d.glsl", "iv_transforms.glsl"},
    {"hftaperx", "hfTaperX", k_group, k_target_4r, eval_taper_x, "hf_taperx", "taper_x.glsl",
     k_helpers, iv_taper_x, "iv_taper_x.glsl", "iv_transforms.glsl"},
    {"hftapery", "hfTaperY", k_group, k_target_4r, eval_taper_y, "hf_tapery", "taper_y.glsl",
     k_helpers, iv_taper_y, "iv_taper_y.glsl", "iv_transforms.glsl"},
    {"hftaperz", "hfTaperZ", k_group, k_target_4r, eval_taper_z, "hf_taperz", "taper_z.glsl",
     k_helpers, iv_taper_z, "iv_taper_z.glsl", "iv_transforms.glsl"},
    {"hfspacemapcubic", "hfSpaceMapCubic", k_group, k_space_map, eval_space_map_cubic,
     "hf_spacemapcubic", "space_map_cubic.glsl", k_helpers, iv_space_map_cubic, "iv_space_map_cubic.glsl", "iv_transforms.glsl"},
    {"hfspacemapexp", "hfSpaceMapExp", k_group, k_space_map, eval_space_map_exp, "hf_spacemapexp",
     "space_map_exp.glsl", k_helpers, iv_space_map_exp, "iv_space_map_exp.glsl", "iv_transforms.glsl"},
};

} // namespace

std::span<const Builtin> transformation_builtins() { return k_rows; }

} // namespace hf
