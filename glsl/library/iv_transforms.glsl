// Pieces shared by the interval forms of the space transformations (docs/interval.md). Twin:
// the iv_* helpers of hf2glsl/library/transformations.cpp.

// hf_rotate_pair over intervals: (a cos + b sin, -a sin + b cos), as two intervals in a mat2
// (columns).
mat2 hf_iv_rotate_pair(vec2 a, vec2 b, vec2 theta) {
    vec2 c = hf_iv_cos(theta);
    vec2 s = hf_iv_sin(theta);
    return mat2(hf_iv_add(hf_iv_mul(a, c), hf_iv_mul(b, s)),
                hf_iv_add(hf_iv_neg(hf_iv_mul(a, s)), hf_iv_mul(b, c)));
}

vec2 hf_iv_twist_angle(vec2 coord, vec2 c1, vec2 c2, vec2 theta1, vec2 theta2) {
    vec2 t = hf_iv_divide(hf_iv_sub(coord, c1), hf_iv_sub(c2, c1));
    return hf_iv_add(hf_iv_mul(hf_iv_sub(vec2(1.0), t), theta1), hf_iv_mul(t, theta2));
}

// hf_taper_scale over an interval coordinate: before small values are replaced it is monotone in
// the coordinate (s1 below c1, linear, s2 above c2; a step when c2 <= c1), so it lies between its
// values at the interval's ends; a scale of magnitude below EPS is 1. Needs single-number
// parameters.
vec2 hf_iv_taper_scale(vec2 coord, vec2 c1, vec2 c2, vec2 s1, vec2 s2) {
    if (!hf_iv_is_point(c1) || !hf_iv_is_point(c2) || !hf_iv_is_point(s1) || !hf_iv_is_point(s2)) {
        hf_give_up();
        return vec2(1.0);
    }
    vec2 at = vec2(0.0);
    for (int k = 0; k < 2; ++k) {
        float v = k == 0 ? coord.x : coord.y;
        float t = c2.x - c1.x >= HF_EPS ? (v - c1.x) / (c2.x - c1.x) : 0.0;
        at[k] = v < c1.x ? s1.x : (v > c2.x ? s2.x : (1.0 - t) * s1.x + t * s2.x);
    }
    vec2 s = hf_iv_widen_by(vec2(min(at.x, at.y), max(at.x, at.y)),
                            4.0 * max(abs(s1.x), abs(s2.x)));
    vec2 kept = vec2(hf_inf(), -hf_inf());
    if (s.x <= -HF_EPS) {
        kept = hf_iv_hull(kept, vec2(s.x, min(s.y, -HF_EPS)));
    }
    if (s.y >= HF_EPS) {
        kept = hf_iv_hull(kept, vec2(max(s.x, HF_EPS), s.y));
    }
    if (s.x < HF_EPS && s.y > -HF_EPS) {
        kept = hf_iv_hull(kept, vec2(1.0));
    }
    return kept;
}

// a / s for a scale s that avoids (-EPS, EPS) (never fails).
vec2 hf_iv_scaled(vec2 a, vec2 s) {
    bool was_failed = hf_failed;
    vec2 r = s.x < 0.0 && s.y > 0.0
                 ? hf_iv_hull(hf_iv_divide(a, vec2(s.x, -HF_EPS)), hf_iv_divide(a, vec2(HF_EPS, s.y)))
                 : hf_iv_divide(a, s);
    hf_failed = was_failed;
    return r;
}

// One displacement of a space map over the interval point p (three intervals, the columns of
// a mat3x2): p minus w delta, the weight w decreasing in |e|^2 (the cubic fall-off, cut at 1, or
// exp(-|e|^2)) bounded at the ends of e^2's interval. Needs single-number target, source and b
// (each a column triple); gives up otherwise.
mat3x2 hf_iv_space_map_step(mat3x2 p, mat3x2 target, mat3x2 source, mat3x2 b, bool cubic) {
    vec3 t = vec3(target[0].x, target[1].x, target[2].x);
    vec3 delta = t - vec3(source[0].x, source[1].x, source[2].x);
    vec2 e2 = vec2(0.0);
    for (int j = 0; j < 3; ++j) {
        if (!hf_iv_is_point(target[j]) || !hf_iv_is_point(source[j]) || !hf_iv_is_point(b[j])) {
            hf_give_up();
        }
        vec2 scale = hf_iv_mul(vec2(b[j].x), hf_iv_add(vec2(1.0), vec2(abs(delta[j]))));
        e2 = hf_iv_add(e2, hf_iv_square(hf_iv_divide(hf_iv_sub(p[j], vec2(t[j])), scale)));
    }
    vec2 rho = sqrt(max(e2, vec2(0.0)));
    vec2 w = cubic ? vec2(rho.y <= 1.0 ? (1.0 - rho.y) * (1.0 - rho.y) * (1.0 - rho.y) / (1.0 + rho.y)
                                       : 0.0,
                          rho.x <= 1.0 ? (1.0 - rho.x) * (1.0 - rho.x) * (1.0 - rho.x) / (1.0 + rho.x)
                                       : 0.0)
                   : vec2(exp(-e2.y), exp(-max(e2.x, 0.0)));
    w = hf_iv_widen_by(w, 8.0);
    for (int j = 0; j < 3; ++j) {
        p[j] = hf_iv_sub(p[j], hf_iv_mul(w, vec2(delta[j])));
    }
    return p;
}
