// requires: axis_shapes.glsl
// Pieces shared by the interval forms of the primitives (section 2, docs/interval.md). Twin: the
// iv_* helpers of hf2glsl/library/primitives.cpp.

// dot(d, d) as a sum of squares (each square is tight).
vec2 hf_iv_sum_of_squares(vec2 dx, vec2 dy, vec2 dz) {
    return hf_iv_add(hf_iv_add(hf_iv_square(dx), hf_iv_square(dy)), hf_iv_square(dz));
}

// Whether |v| < EPS: 1 for every value of a, 0 for none, -1 for some.
int hf_iv_below_eps(vec2 a) {
    if (a.x > -HF_EPS && a.y < HF_EPS) {
        return 1;
    }
    return (a.x >= HF_EPS || a.y <= -HF_EPS) ? 0 : -1;
}

// Whether v < 0: 1 for every value, 0 for none, -1 for some.
int hf_iv_negative(vec2 a) {
    return a.y < 0.0 ? 1 : (a.x >= 0.0 ? 0 : -1);
}

// Two sentinel tests combined: 1 when one holds for every value, 0 when none holds, else -1.
int hf_iv_any_sentinel(int a, int b) {
    if (a == 1 || b == 1) {
        return 1;
    }
    return (a < 0 || b < 0) ? -1 : 0;
}

// The sentinel (1), giving up (-1), or the formula's value (0) for a combined sentinel test.
vec2 hf_iv_sentinel_or(int sentinel, vec2 formula) {
    if (sentinel == 1) {
        return vec2(HF_SENTINEL);
    }
    if (sentinel < 0) {
        return hf_iv_no_form();
    }
    return formula;
}

vec2 hf_iv_cylinder_value(vec2 u, vec2 v, vec2 r) {
    return hf_iv_sub(hf_iv_sub(hf_iv_square(r), hf_iv_square(u)), hf_iv_square(v));
}

vec2 hf_iv_ell_cyl_value(vec2 u, vec2 v, vec2 a, vec2 b) {
    int sentinel = hf_iv_any_sentinel(hf_iv_below_eps(a), hf_iv_below_eps(b));
    if (sentinel != 0) {
        return hf_iv_sentinel_or(sentinel, vec2(0.0));
    }
    vec2 su = hf_iv_divide(u, a);
    vec2 sv = hf_iv_divide(v, b);
    return hf_iv_sub(hf_iv_sub(vec2(1.0), hf_iv_square(su)), hf_iv_square(sv));
}

vec2 hf_iv_ell_cone_value(vec2 axial, vec2 u, vec2 v, vec2 a, vec2 b) {
    vec2 su = hf_iv_divide(u, a);
    vec2 sv = hf_iv_divide(v, b);
    return hf_iv_sub(hf_iv_sub(hf_iv_square(axial), hf_iv_square(su)), hf_iv_square(sv));
}

// tube^2 - axial^2 - (rho - ring)^2, rho = sqrt(u^2 + v^2): the point formula regrouped, widened
// by the magnitude of the point formula's terms (it loses them to cancellation).
vec2 hf_iv_torus_value(vec2 axial, vec2 u, vec2 v, vec2 ring, vec2 tube) {
    if (hf_iv_is_point(axial) && hf_iv_is_point(u) && hf_iv_is_point(v) && hf_iv_is_point(ring) &&
        hf_iv_is_point(tube)) {
        return hf_iv_exact(hf_torus_value(axial.x, u.x, v.x, ring.x, tube.x));
    }
    vec2 rho2 = hf_iv_add(hf_iv_square(u), hf_iv_square(v));
    vec2 rho = hf_iv_sqrt(rho2);
    vec2 r = hf_iv_sub(hf_iv_sub(hf_iv_square(tube), hf_iv_square(axial)),
                       hf_iv_square(hf_iv_sub(rho, ring)));
    float ring_max = max(abs(ring.x), abs(ring.y));
    float tube_max = max(abs(tube.x), abs(tube.y));
    float magnitude = tube_max * tube_max + hf_iv_square(axial).y + rho2.y + ring_max * ring_max +
                      2.0 * ring_max * rho.y;
    return hf_iv_widen_by(r, 8.0 * magnitude);
}

// (p - lo) (hi - p) over p: a concave parabola with its top at (lo + hi) / 2, exact for single
// numbers lo and hi, the product of intervals otherwise.
vec2 hf_iv_slab(vec2 p, vec2 lo, vec2 hi) {
    if (!hf_iv_is_point(lo) || !hf_iv_is_point(hi) || hf_iv_is_point(p)) {
        return hf_iv_mul(hf_iv_sub(p, lo), hf_iv_sub(hi, p));
    }
    float l = lo.x;
    float h = hi.x;
    float at_lo = (p.x - l) * (h - p.x);
    float at_hi = (p.y - l) * (h - p.y);
    vec2 r = vec2(min(at_lo, at_hi), max(at_lo, at_hi));
    float top = 0.5 * (l + h);
    if (p.x < top && top < p.y) {
        r.y = max(r.y, (top - l) * (h - top));
    }
    float magnitude = max(abs(p.x - l), abs(p.y - l)) * max(abs(h - p.x), abs(h - p.y));
    return hf_iv_widen_by(r, 8.0 * magnitude);
}

// metaball_term of primitives.cpp: the metaball kernel at distance r of an element of radius
// d > 0, times b.
float hf_metaball_term(float r, float b, float d) {
    float rd = r / d;
    if (r <= d / 3.0) {
        return b * (1.0 - 3.0 * rd * rd);
    }
    if (r < d) {
        return 1.5 * b * (1.0 - rd) * (1.0 - rd);
    }
    return 0.0;
}

// soft_term of primitives.cpp: the soft-object kernel at squared distance r2, radius d > 0.
float hf_soft_term(float r2, float d) {
    if (!(sqrt(r2) <= d)) {
        return 0.0;
    }
    float d2 = d * d;
    float q = r2 / d2;
    return 1.0 - 22.0 * q / 9.0 + 17.0 * q * q / 9.0 - 4.0 * q * q * q / 9.0;
}

// Whether d > 0: 1 for every value, 0 for none, -1 when it differs or d is not a single number.
int hf_iv_positive_radius(vec2 d) {
    if (d.y <= 0.0) {
        return 0;
    }
    return hf_iv_is_point(d) ? 1 : -1;
}

// t^n for a whole n >= 0 by squares.
vec2 hf_iv_whole_power(vec2 t, int n) {
    if (n == 0) {
        return vec2(1.0);
    }
    vec2 r = n % 2 == 0 ? hf_iv_square(t) : t;
    for (int q = n % 2 == 0 ? 2 : 1; q < n; q += 2) {
        r = hf_iv_mul(r, hf_iv_square(t));
    }
    return r;
}

// hf_bernstein(i, deg, t) over an interval t, widened for the point form's order of roundings.
vec2 hf_iv_bernstein(int i, int deg, vec2 t) {
    float coefficient = 1.0;
    for (int q = 1; q <= i; ++q) {
        coefficient *= float(deg - i + q) / float(q);
    }
    vec2 r = hf_iv_mul(hf_iv_mul(vec2(coefficient), hf_iv_whole_power(t, i)),
                       hf_iv_whole_power(hf_iv_sub(vec2(1.0), t), deg - i));
    return hf_iv_widen_by(r, 8.0 * float(deg + 1) * max(abs(r.x), abs(r.y)));
}
