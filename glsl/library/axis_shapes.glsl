// Formulas shared by the axis-aligned primitive families (cylinders, elliptic cylinders, cones,
// tori). `axial` is the coordinate along the axis, `u` and `v` the two others, all relative to
// the centre. Twin: the helpers at the top of hf2glsl/library/primitives.cpp.

float hf_cylinder_value(float u, float v, float r) {
    return r * r - u * u - v * v;
}

float hf_ell_cyl_value(float u, float v, float a, float b) {
    if (abs(a) < HF_EPS || abs(b) < HF_EPS) {
        return HF_SENTINEL;
    }
    float su = u / a;
    float sv = v / b;
    return 1.0 - su * su - sv * sv;
}

float hf_ell_cone_value(float axial, float u, float v, float a, float b) {
    float su = hf_divide(u, a);
    float sv = hf_divide(v, b);
    return axial * axial - su * su - sv * sv;
}

float hf_torus_value(float axial, float u, float v, float ring, float tube) {
    return tube * tube - axial * axial - u * u - v * v - ring * ring +
           2.0 * ring * sqrt(u * u + v * v);
}
