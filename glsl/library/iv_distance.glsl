// requires: math.glsl, iv_math.glsl
// Pieces shared by the interval forms of the distance primitives (docs/interval.md). Twin: the
// iv_* helpers of hf2glsl/library/distance.cpp.

vec2 hf_iv_d_cone_value(vec2 axial, vec2 u, vec2 v, vec2 r) {
    vec2 tau = hf_atan_iv(r);
    vec2 radial = hf_iv_sqrt(hf_iv_add(hf_iv_square(u), hf_iv_square(v)));
    return hf_iv_neg(hf_iv_sub(hf_iv_mul(radial, hf_iv_cos(tau)),
                               hf_iv_mul(hf_iv_abs(axial), hf_iv_sin(tau))));
}

vec2 hf_iv_d_torus_value(vec2 axial, vec2 u, vec2 v, vec2 ring, vec2 tube) {
    vec2 radial = hf_iv_sub(hf_iv_sqrt(hf_iv_add(hf_iv_square(u), hf_iv_square(v))), ring);
    return hf_iv_neg(hf_iv_sub(hf_iv_sqrt(hf_iv_add(hf_iv_square(radial), hf_iv_square(axial))),
                               tube));
}

// The value `centre` of a 1-Lipschitz point form at the box's centre plus or minus the
// half-diagonal h, widened by the rounding of the point form at scale `magnitude`; unknown when
// the centre's evaluation failed (`failed`).
vec2 hf_iv_lipschitz(float centre, bool failed, float h, float magnitude) {
    if (failed || hf_is_nan(centre) || abs(centre) > HF_FLT_MAX) {
        return hf_interval_unknown();
    }
    return hf_iv_widen_by(vec2(centre - h, centre + h), 1024.0 * (abs(centre) + h + magnitude));
}
