// s^3 times the Cauchy kernel integrated over the triangle (a1, a2, a3) (area), at point x; s
// must not be 0. Sets `degenerate` and returns 0 when the triangle has no area: its longest edge
// has length 0 or the height on that edge is at most EPS times its length (the reference divides
// by zero). q, C^2 and r2 come from the coordinates v and w (distance from the plane). Twin:
// triangle_kernel() in hf2glsl/library/convolution.cpp.
float hf_conv_triangle_kernel(vec3 x, vec3 a1, vec3 a2, vec3 a3, float s, out bool degenerate) {
    // Relabel the vertices so that a1-a2 is the longest edge, as the reference does.
    float len0 = length(a2 - a1);
    float len1 = length(a3 - a2);
    float len2 = length(a1 - a3);
    if (len1 >= len2 && len1 > len0) {
        vec3 first = a1;
        a1 = a2;
        a2 = a3;
        a3 = first;
    } else if (len2 >= len1 && len2 > len0) {
        vec3 first = a1;
        a1 = a3;
        a3 = a2;
        a2 = first;
    }
    vec3 a21 = a2 - a1;
    float longest = length(a21);
    if (longest == 0.0) {
        degenerate = true;
        return 0.0;
    }
    // The foot of the perpendicular from a3 on the line a1 a2.
    vec3 foot = a1 - dot(a21, a1 - a3) / (longest * longest) * a21;
    float h = length(a3 - foot);
    if (h <= HF_EPS * longest) {
        degenerate = true;
        return 0.0;
    }
    degenerate = false;
    vec3 u_axis = normalize(a2 - foot);
    vec3 v_axis = (a3 - foot) / h;
    vec3 d = x - foot;
    float u = dot(d, u_axis);
    float v = dot(d, v_axis);
    float w = dot(d, cross(u_axis, v_axis));
    float e1 = length(a1 - foot);
    float e2 = length(a2 - foot);
    float g = v - h;
    float m = e2 * g + u * h;
    float k = u * h - e1 * g;
    float q = 1.0 / (s * s) + w * w;
    float c2 = q + v * v;
    float c = sqrt(c2);
    float r2 = q + g * g;
    float big_a = sqrt(e1 * e1 * r2 + h * h * (q + u * u) - 2.0 * e1 * h * u * g);
    float big_b = sqrt(e2 * e2 * r2 + h * h * (q + u * u) + 2.0 * e2 * h * u * g);
    float n1 = e1 + u;
    float n2 = e2 - u;
    float n3 = e1 * n1 + v * h;
    float n4 = -e1 * u - g * h;
    float n5 = -e2 * n2 - v * h;
    float n6 = -e2 * u + g * h;
    float arc1 = k * (atan(n3 / big_a) + atan(n4 / big_a)) / big_a;
    float arc2 = m * (atan(n5 / big_b) + atan(n6 / big_b)) / big_b;
    float arc3 = v * (atan(n1 / c) + atan(n2 / c)) / c;
    return (arc1 + arc2 + arc3) / (2.0 * q * s);
}
