// The value of hfSuperell from the scaled distances s = |d / (a, b, c)|: 1 - m^(2/s1)
// (1 + (min/m)^(2/s2))^(s2/s1) - s.z^(2/s1), m = max(s.x, s.y) (the point form and the interval
// form's corners). Twin: superell_value() in hf2glsl/library/primitives.cpp.
float hf_superell_value(vec3 s, float s1, float s2) {
    float big = max(s.x, s.y);
    float xy = big == 0.0 ? 0.0
                          : pow(big, 2.0 / s1) *
                                pow(1.0 + pow(min(s.x, s.y) / big, 2.0 / s2), s2 / s1);
    float w = pow(s.z, 2.0 / s1);
    return 1.0 - xy - w;
}
