// hfSawtooth(t, n, a, f): 0 for n <= 1 (n truncated toward 0), else
// (2/(a pi)) (1/2 - sum over i = 1..n-1 of sin(2 pi i f t)/i). Fails for more than HF_LOOP_CAP
// terms and for a = 0. Twin: eval_sawtooth() in hf2glsl/library/distance.cpp.
float hf_sawtoothHF_SUFFIX(float t, float n, float a, float f) {
    const float pi = 3.14159265358979323846;
    float terms = trunc(n);
    if (terms <= 1.0) {
        return 0.0;
    }
    if (!(terms <= float(HF_LOOP_CAP))) {
        hf_fail();
        return 0.0;
    }
    if (a == 0.0) {
        hf_fail();
        return 0.0;
    }
    float sum = 0.5;
    for (int i = 1; i < int(terms); ++i) {
        sum -= sin(2.0 * pi * float(i) * f * t) / float(i);
    }
    return sum * (2.0 / (a * pi));
}
