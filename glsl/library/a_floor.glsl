// hfA_Floor(a): the reference's (int)a, truncation towards 0, and INT_MIN where a does not fit
// an int (NaN included), as x86-64 gives it.
// Twin: eval_floor() in hf2glsl/library/attributes.cpp.
float hf_a_floorHF_SUFFIX(float a) {
    return (a > -2147483649.0 && a < 2147483648.0) ? trunc(a) : -2147483648.0;
}
