// Tape forms of the attribute functions of LIBRARY.md section 7 that the models use
// (hf2glsl/library/attributes.cpp, line for line): they write s[] registers.

#include <algorithm>
#include <cmath>

#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

// Writes `value` into element `i` of array argument `k` where `where` holds (and it exists).
void put_where(const Call& call, V where, std::size_t k, std::size_t i, V value) {
    std::vector<Reg>& array = *call.args[k].array;
    if (i < array.size()) {
        array[i] = select(where, value, V{&call.tape, array[i]}).r;
    }
}

V at_least_zero(V f) { return less_equal(f.k(0.0), f); }

Reg set_color(Call& call) {
    const V inside = at_least_zero(real(call, 0));
    put_where(call, inside, 1, 0, real(call, 2));
    put_where(call, inside, 1, 1, real(call, 3));
    put_where(call, inside, 1, 2, real(call, 4));
    return call.tape.constant(1.0);
}

Reg set_attributes(Call& call) {
    const V inside = at_least_zero(real(call, 0));
    const std::size_t n = std::min(call.args[1].array->size(), call.args[2].array->size());
    for (std::size_t i = 0; i < n; ++i) {
        put_where(call, inside, 1, i, element(call, 2, i));
    }
    return call.tape.constant(1.0);
}

// (f - fmin) / (fmax - fmin), a plain C division: lowered where fmax - fmin is a constant at
// least EPS in magnitude.
bool lerp_parameter(Call& call, V& t) {
    const V range = real(call, 5) - real(call, 4);
    if (!range.constant() || !(std::abs(range.value()) >= k_eps)) {
        call.reason = "with fmax - fmin not a constant of at least 1e-6 has no tape form yet";
        return false;
    }
    t = plain_divide(real(call, 3) - real(call, 4), range);
    return true;
}

void blend_attributes(const Call& call, V t) {
    const V zero = t.k(0.0);
    const V one = t.k(1.0);
    std::vector<Reg>& s = *call.args[0].array;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const V v1 = at(call, 1, i);
        const V v2 = at(call, 2, i);
        s[i] = select(less(t, zero), v1, select(less(one, t), v2, (1.0 - t) * v1 + t * v2)).r;
    }
}

template <bool Cubic> Reg lerp(Call& call) {
    V t{&call.tape, k_none};
    if (!lerp_parameter(call, t)) {
        return k_none;
    }
    if constexpr (Cubic) {
        t = t * t * (3.0 - 2.0 * t);
    }
    blend_attributes(call, t);
    return t.r;
}

Reg clamp(Call& call) {
    const V f = real(call, 0);
    const V a = real(call, 1);
    const V b = real(call, 2);
    return select(less(f, a), a, select(less(b, f), b, f)).r;
}

Reg pulse(Call& call) {
    const V f = real(call, 0);
    return select(logical_or(less(f, real(call, 1)), less(real(call, 2), f)), f.k(0.0), f.k(1.0)).r;
}

Reg step(Call& call) {
    const V f = real(call, 0);
    return select(less(f, real(call, 1)), f.k(0.0), f.k(1.0)).r;
}

constexpr ExpansionRow k_rows[] = {
    {"hfa_setcolor", set_color}, {"hfa_setattributes", set_attributes},
    {"hfa_lerp", lerp<false>},   {"hfa_cerp", lerp<true>},
    {"hfa_clamp", clamp},        {"hfa_pulse", pulse},
    {"hfa_step", step},
};

} // namespace

std::span<const ExpansionRow> attribute_expansions() { return k_rows; }

} // namespace hf::tape
