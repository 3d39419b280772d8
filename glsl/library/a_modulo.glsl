// hfA_Modulo(a, b): a - n b with n = (int)(a / b) (INT_MIN where it does not fit), plus b where
// that is negative.
// Twin: eval_modulo() in hf2glsl/library/attributes.cpp.
float hf_a_moduloHF_SUFFIX(float a, float b) {
    float q = a / b;
    float n = (q > -2147483649.0 && q < 2147483648.0) ? trunc(q) : -2147483648.0;
    float r = a - n * b;
    return r < 0.0 ? r + b : r;
}
