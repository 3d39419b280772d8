// a0 / (1 + (f1/a1)^2 + (f2/a2)^2), the displacement of the blends. Twin: blend_bump() in
// hf2glsl/library/blends.cpp.
float hf_blend_bump(float f1, float f2, float a0, float a1, float a2) {
    float s1 = hf_divide(f1, a1);
    float s2 = hf_divide(f2, a2);
    return a0 / (1.0 + s1 * s1 + s2 * s2);
}
