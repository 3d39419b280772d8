// Formulas shared by the distance primitives (hfDCone*, hfDTorus*). `axial` is the coordinate
// along the axis, `u` and `v` the two others, all relative to the centre. Twin: the helpers at
// the top of hf2glsl/library/distance.cpp.

// Minus the distance to the double cone of half-angle atan(r) about the axis.
float hf_d_cone_value(float axial, float u, float v, float r) {
    float tau = atan(r);
    return -(sqrt(u * u + v * v) * cos(tau) - abs(axial) * sin(tau));
}

// Minus the distance to the torus with ring radius `ring` about the axis and tube radius `tube`.
float hf_d_torus_value(float axial, float u, float v, float ring, float tube) {
    float radial = sqrt(u * u + v * v) - ring;
    return -(sqrt(radial * radial + axial * axial) - tube);
}
