// The Cauchy kernel 1/(1 + S^2 r^2)^2 integrated along the segment b -> e (arc length), at point
// x. The segment must have a non-zero length and s must not be 0. P^2 and Q^2 come from the
// distances to the line and to e. Twin: segment_kernel() in hf2glsl/library/convolution.cpp.
float hf_conv_segment(vec3 x, vec3 b, vec3 e, float s) {
    float l = length(e - b);
    vec3 axis = (e - b) / l;
    vec3 d = x - b;
    float t = dot(d, axis);
    vec3 off_line = d - t * axis;
    float s2 = s * s;
    float p2 = 1.0 + s2 * dot(off_line, off_line);
    float p = sqrt(p2);
    float q2 = 1.0 + s2 * dot(x - e, x - e);
    return t / (2.0 * p2 * (p2 + s2 * t * t)) + (l - t) / (2.0 * p2 * q2) +
           (atan(s * t / p) + atan(s * (l - t) / p)) / (2.0 * s * p2 * p);
}
