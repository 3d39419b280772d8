// Pieces shared by the interval forms of the convolution surfaces (docs/interval.md): the Cauchy
// kernel k(r) = 1/(1 + S^2 r^2)^2 decreases in the distance r, so a primitive's contribution is
// bounded by the kernel at bounds of the box's distance to its skeleton. Twin: the iv_* helpers
// of hf2glsl/library/convolution.cpp.

// The centre of the box of an interval point.
vec3 hf_iv_box_centre(vec2 x[3]) {
    return 0.5 * vec3(x[0].x + x[0].y, x[1].x + x[1].y, x[2].x + x[2].y);
}

// Half the diagonal of the box of an interval point.
float hf_iv_box_half_diagonal(vec2 x[3]) {
    return 0.5 * length(vec3(x[0].y - x[0].x, x[1].y - x[1].x, x[2].y - x[2].x));
}

// Whether three intervals are single numbers; `v` gets them.
bool hf_iv_point3(vec2 a, vec2 b, vec2 c, out vec3 v) {
    v = vec3(a.x, b.x, c.x);
    return hf_iv_is_point(a) && hf_iv_is_point(b) && hf_iv_is_point(c);
}

// k(r) for r in [r_lo, r_hi], r_lo >= 0: [k(r_hi), k(r_lo)].
vec2 hf_iv_cauchy_kernel(float r_lo, float r_hi, float s) {
    float q_lo = 1.0 + s * s * r_hi * r_hi;
    float q_hi = 1.0 + s * s * r_lo * r_lo;
    return vec2(1.0 / (q_lo * q_lo), 1.0 / (q_hi * q_hi));
}

// The largest |k'(r)| = 4 S^2 r / (1 + S^2 r^2)^3 over [r_lo, r_hi] (its peak is at
// r = 1 / (|S| sqrt 5)).
float hf_iv_kernel_slope(float r_lo, float r_hi, float s) {
    float r = clamp(1.0 / (abs(s) * 2.2360679775), r_lo, r_hi);
    float q = 1.0 + s * s * r * r;
    return 4.0 * s * s * r / (q * q * q);
}

// The common part of `a` and the value at the box's centre plus or minus slope times the
// half-diagonal; the latter alone when rounding makes them disjoint.
vec2 hf_iv_with_slope(vec2 a, float centre_value, float slope, float half_diagonal) {
    float reach = slope * half_diagonal;
    vec2 lipschitz = vec2(centre_value - reach, centre_value + reach);
    vec2 both = vec2(max(a.x, lipschitz.x), min(a.y, lipschitz.y));
    return both.x <= both.y ? both : lipschitz;
}

// The segment kernel at squared distance r2 from the segment's line and position t along it;
// adds the magnitudes of its terms to `magnitude`.
float hf_iv_segment_kernel_rt(float r2, float t, float l, float s, inout float magnitude) {
    float s2 = s * s;
    float p2 = 1.0 + s2 * r2;
    float p = sqrt(p2);
    float q2 = 1.0 + s2 * (r2 + (l - t) * (l - t));
    float first = t / (2.0 * p2 * (p2 + s2 * t * t));
    float second = (l - t) / (2.0 * p2 * q2);
    float a1 = atan(s * t / p);
    float a2 = atan(s * (l - t) / p);
    float denominator = 2.0 * s * p2 * p;
    magnitude += abs(first) + abs(second) + (abs(a1) + abs(a2)) / abs(denominator);
    return first + second + (a1 + a2) / denominator;
}

// One segment's kernel over the box x: decreasing in the distance r to the line and, along the
// line, largest at t = l/2 and decreasing away from it.
vec2 hf_iv_segment_kernel(vec2 x[3], vec3 b, vec3 e, float s) {
    float l = length(e - b);
    vec3 axis = (e - b) / l;
    vec2 d[3] = vec2[3](hf_iv_sub(x[0], vec2(b.x)), hf_iv_sub(x[1], vec2(b.y)),
                        hf_iv_sub(x[2], vec2(b.z)));
    vec2 t = vec2(0.0);
    vec2 r2 = vec2(0.0);
    for (int i = 0; i < 3; ++i) {
        t = hf_iv_add(t, hf_iv_mul(d[i], vec2(axis[i])));
        // Component i of d - t axis = (I - axis axis^T) d.
        vec3 row = -axis[i] * axis;
        row[i] += 1.0;
        vec2 off = hf_iv_add(hf_iv_add(hf_iv_mul(d[0], vec2(row.x)), hf_iv_mul(d[1], vec2(row.y))),
                             hf_iv_mul(d[2], vec2(row.z)));
        r2 = hf_iv_add(r2, hf_iv_square(off));
    }
    vec3 dc = hf_iv_box_centre(x) - b;
    float h = hf_iv_box_half_diagonal(x);
    float rc = length(dc - dot(dc, axis) * axis);
    float r_lo = max(0.0, rc - h);
    float r_hi = rc + h;
    r2 = vec2(max(max(r2.x, r_lo * r_lo), 0.0), min(r2.y, r_hi * r_hi));
    float top = clamp(0.5 * l, t.x, t.y);
    float magnitude = 0.0;
    float upper = hf_iv_segment_kernel_rt(r2.x, top, l, s, magnitude);
    float lower = min(hf_iv_segment_kernel_rt(r2.y, t.x, l, s, magnitude),
                      hf_iv_segment_kernel_rt(r2.y, t.y, l, s, magnitude));
    return hf_iv_widen_by(vec2(lower, upper), 64.0 * magnitude);
}
