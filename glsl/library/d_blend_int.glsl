// hfDBlendInt(f1, f2, r): the stripe |f2 - f1| <= r blends, min outside it (both outside tests
// run in turn, the second wins). Twin: eval_d_blend_int() in hf2glsl/library/distance.cpp.
float hf_dblendintHF_SUFFIX(float f1, float f2, float r) {
    if (f2 <= f1 + r && f2 >= f1 - r) {
        return hf_sardef_stripe_intersection(f1, f2, r);
    }
    float d = 0.0;
    if (f2 < f1 - r) {
        d = f2;
    }
    if (f2 > f1 + r) {
        d = f1;
    }
    return d;
}
