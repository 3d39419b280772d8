// hfA_Spline(s, knots, x, xmin, xmax): a Catmull-Rom spline through the knots (s's length values
// each; 0 past the array's end) at u = (x - xmin) / (xmax - xmin): the first knot for u < 0, the
// last for u > 1; 1. At u = 1 (the last span's end) the reference goes three spans back.
// Twin: eval_spline() in hf2glsl/library/attributes.cpp.
float hf_a_splineHF_SUFFIX(inout float s[HF_LEN_0], float knots[HF_LEN_1], float x, float xmin,
                           float xmax) {
    int n = HF_LEN_0;
    int size = HF_LEN_1 / n;
    float u = (x - xmin) / (xmax - xmin);
    if (u < 0.0 || u > 1.0) {
        int first = u < 0.0 ? 0 : (size - 1) * n;
        for (int i = 0; i < n; ++i) {
            int k = first + i;
            s[i] = k >= 0 && k < HF_LEN_1 ? knots[k] : 0.0;
        }
        return 1.0;
    }
    int spans = size - 3;
    u *= float(spans);
    // The reference's (int)u: INT_MIN for NaN, whose knots then all lie before the array.
    bool span_fits = u > -2147483649.0 && u < 2147483648.0;
    int span = span_fits ? int(u) : 0;
    if (span >= spans) {
        span = spans - 3;
    }
    u -= span_fits ? float(span) : -2147483648.0;
    for (int i = 0; i < n; ++i) {
        float k[4];
        for (int j = 0; j < 4; ++j) {
            int at = (span + j) * n + i;
            k[j] = span_fits && at >= 0 && at < HF_LEN_1 ? knots[at] : 0.0;
        }
        float c3 = -0.5 * k[0] + 1.5 * k[1] + -1.5 * k[2] + 0.5 * k[3];
        float c2 = 1.0 * k[0] + -2.5 * k[1] + 2.0 * k[2] + -0.5 * k[3];
        float c1 = -0.5 * k[0] + 0.5 * k[2];
        float c0 = k[1];
        s[i] = ((c3 * u + c2) * u + c1) * u + c0;
    }
    return 1.0;
}
