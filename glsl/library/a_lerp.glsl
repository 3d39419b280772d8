// hfA_Lerp(s, s1, s2, f, fmin, fmax): t = (f - fmin) / (fmax - fmin), returned unclamped; s = s1 where t < 0, s2 where t > 1, else (1-t) s1 + t s2 (0 past s1's or s2's end).
// Twin: eval_lerp() in hf2glsl/library/attributes.cpp.
float hf_a_lerpHF_SUFFIX(inout float s[HF_LEN_0], float s1[HF_LEN_1], float s2[HF_LEN_2], float f,
                         float fmin, float fmax) {
    float t = (f - fmin) / (fmax - fmin);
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
