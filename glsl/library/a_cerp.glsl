// hfA_Cerp: as hfA_Lerp with t replaced by t^2 (3 - 2t) before the tests, as the reference.
// Twin: eval_cerp() in hf2glsl/library/attributes.cpp.
float hf_a_cerpHF_SUFFIX(inout float s[HF_LEN_0], float s1[HF_LEN_1], float s2[HF_LEN_2], float f,
                         float fmin, float fmax) {
    float t = (f - fmin) / (fmax - fmin);
    t = t * t * (3.0 - 2.0 * t);
    for (int i = 0; i < HF_LEN_0; ++i) {
        float v1 = i < HF_LEN_1 ? s1[i] : 0.0;
        float v2 = i < HF_LEN_2 ? s2[i] : 0.0;
        // A NaN t (fmin == fmax) makes every element NaN, as in C; the compiler would fold
        // NaN * 0 to 0 where an element of s1 or s2 is past its end.
        s[i] = isnan(t) ? uintBitsToFloat(0x7fc00000u)
                        : (t < 0.0 ? v1 : (t > 1.0 ? v2 : (1.0 - t) * v1 + t * v2));
    }
    return t;
}
