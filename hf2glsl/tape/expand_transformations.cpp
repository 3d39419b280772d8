// Tape forms of LIBRARY.md section 4 (hf2glsl/library/transformations.cpp, line for line): each
// writes the rewritten point's registers into the caller's array and returns 1.

#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

Reg store(const Call& call, V3 p) {
    store_point(call, 0, p.x, p.y, p.z);
    return p.x.t->constant(1.0);
}

// (a, b) rotated as the reference's inverse rotations do: (a cos + b sin, -a sin + b cos).
std::pair<V, V> rotate_pair(V a, V b, V theta) {
    const V c = cos(theta);
    const V s = sin(theta);
    return {a * c + b * s, -a * s + b * c};
}

template <int Axis> V3 rotate(V3 p, V theta) {
    if constexpr (Axis == 0) {
        const auto [y, z] = rotate_pair(p.y, p.z, theta);
        return {p.x, y, z};
    } else if constexpr (Axis == 1) {
        const auto [z, x] = rotate_pair(p.z, p.x, theta);
        return {x, p.y, z};
    } else {
        const auto [x, y] = rotate_pair(p.x, p.y, theta);
        return {x, y, p.z};
    }
}

template <int Axis> V coordinate(V3 p) { return Axis == 0 ? p.x : Axis == 1 ? p.y : p.z; }

Reg scale3d(Call& call) {
    const V3 p = point(call, 0);
    return store(
        call, {divide(p.x, real(call, 1)), divide(p.y, real(call, 2)), divide(p.z, real(call, 3))});
}

Reg shift3d(Call& call) {
    const V3 p = point(call, 0);
    return store(call, {p.x - real(call, 1), p.y - real(call, 2), p.z - real(call, 3)});
}

template <int Axis> Reg rotate3d(Call& call) {
    return store(call, rotate<Axis>(point(call, 0), real(call, 1)));
}

template <int Axis> Reg twist(Call& call) {
    const V3 p = point(call, 0);
    const V c1 = real(call, 1);
    const V t = divide(coordinate<Axis>(p) - c1, real(call, 2) - c1);
    const V theta = (1.0 - t) * real(call, 3) + t * real(call, 4);
    return store(call, rotate<Axis>(p, theta));
}

Reg stretch3d(Call& call) {
    const V3 p = point(call, 0);
    const V3 x0 = point(call, 1);
    return store(call, {x0.x + divide(p.x - x0.x, real(call, 2)),
                        x0.y + divide(p.y - x0.y, real(call, 3)),
                        x0.z + divide(p.z - x0.z, real(call, 4))});
}

// taper_scale: s1 below c1, s2 above c2, linear in between (whose division fails only there);
// 1 where it is ~0.
V taper_scale(V coord, V c1, V c2, V s1, V s2) {
    TapeBuilder& tape = *coord.t;
    const V below = less(coord, c1);
    const V above = less(c2, coord);
    const Reg outer = tape.guard();
    const V between = logical_not(logical_or(below, above));
    tape.set_guard(outer == k_none ? between.r : tape.emit(Op::And, outer, between.r));
    const V t = divide(coord - c1, c2 - c1);
    tape.set_guard(outer);
    const V s = select(below, s1, select(above, s2, (1.0 - t) * s1 + t * s2));
    return select(less(abs(s), s.k(k_eps)), s.k(1.0), s);
}

template <int Axis> Reg taper(Call& call) {
    V3 p = point(call, 0);
    const V s = taper_scale(coordinate<Axis>(p), real(call, 1), real(call, 2), real(call, 3),
                            real(call, 4));
    if constexpr (Axis == 0) {
        p.y = plain_divide(p.y, s);
        p.z = plain_divide(p.z, s);
    } else if constexpr (Axis == 1) {
        p.z = plain_divide(p.z, s);
        p.x = plain_divide(p.x, s);
    } else {
        p.x = plain_divide(p.x, s);
        p.y = plain_divide(p.y, s);
    }
    return store(call, p);
}

// Triple k of a 3K-element array argument.
V3 triple(const Call& call, std::size_t arg, std::size_t k) {
    return {element(call, arg, 3 * k), element(call, arg, 3 * k + 1),
            element(call, arg, 3 * k + 2)};
}

// space_map_e: p relative to the target's region of influence.
V3 space_map_e(V3 p, V3 target, V3 delta, V3 b) {
    const V3 scale{b.x * (1.0 + abs(delta.x)), b.y * (1.0 + abs(delta.y)),
                   b.z * (1.0 + abs(delta.z))};
    return {divide(p.x - target.x, scale.x), divide(p.y - target.y, scale.y),
            divide(p.z - target.z, scale.z)};
}

// p - weight * delta.
V3 displaced(V3 p, V weight, V3 delta) {
    return {p.x - weight * delta.x, p.y - weight * delta.y, p.z - weight * delta.z};
}

template <bool Cubic> Reg space_map(Call& call) {
    V3 p = point(call, 0);
    for (std::size_t k = 0; k < call.args[1].array->size() / 3; ++k) {
        const V3 target = triple(call, 2, k);
        const V3 delta = target - triple(call, 1, k);
        const V3 e = space_map_e(p, target, delta, triple(call, 3, k));
        if constexpr (Cubic) {
            const V rho = sqrt_nonnegative(dot3(e.x, e.y, e.z));
            const V weight = plain_divide((1.0 - rho) * (1.0 - rho) * (1.0 - rho), 1.0 + rho);
            const V3 moved = displaced(p, weight, delta);
            const V inside = less_equal(rho, rho.k(1.0));
            p = {select(inside, moved.x, p.x), select(inside, moved.y, p.y),
                 select(inside, moved.z, p.z)};
        } else {
            p = displaced(p, exp(-dot3(e.x, e.y, e.z)), delta);
        }
    }
    return store(call, p);
}

constexpr ExpansionRow k_rows[] = {
    {"hfscale3d", scale3d},
    {"hfshift3d", shift3d},
    {"hfrotate3dx", rotate3d<0>},
    {"hfrotate3dy", rotate3d<1>},
    {"hfrotate3dz", rotate3d<2>},
    {"hftwistx", twist<0>},
    {"hftwisty", twist<1>},
    {"hftwistz", twist<2>},
    {"hfstretch3d", stretch3d},
    {"hftaperx", taper<0>},
    {"hftapery", taper<1>},
    {"hftaperz", taper<2>},
    {"hfspacemapcubic", space_map<true>},
    {"hfspacemapexp", space_map<false>},
};

} // namespace

std::span<const ExpansionRow> transformation_expansions() { return k_rows; }

} // namespace hf::tape
