// Tape forms of LIBRARY.md section 5 (hf2glsl/library/blends.cpp, line for line).

#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

// a0 / (1 + (f1/a1)^2 + (f2/a2)^2); the denominator is >= 1, so the division never fails.
V blend_bump(V f1, V f2, V a0, V a1, V a2) {
    const V s1 = divide(f1, a1);
    const V s2 = divide(f2, a2);
    return plain_divide(a0, 1.0 + square(s1) + square(s2));
}

Reg blend_uni(Call& call) {
    const V f1 = real(call, 0);
    const V f2 = real(call, 1);
    return (set_union(f1, f2) + blend_bump(f1, f2, real(call, 2), real(call, 3), real(call, 4))).r;
}

Reg blend_int(Call& call) {
    const V f1 = real(call, 0);
    const V f2 = real(call, 1);
    return (set_intersection(f1, f2) +
            blend_bump(f1, f2, real(call, 2), real(call, 3), real(call, 4)))
        .r;
}

constexpr ExpansionRow k_rows[] = {{"hfblenduni", blend_uni}, {"hfblendint", blend_int}};

} // namespace

std::span<const ExpansionRow> blend_expansions() { return k_rows; }

} // namespace hf::tape
