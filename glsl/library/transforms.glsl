// Pieces shared by the space transformations. Twin: the helpers at the top of
// hf2glsl/library/transformations.cpp.

// (a, b) rotated as the reference's inverse rotations do: (a cos + b sin, -a sin + b cos).
vec2 hf_rotate_pair(vec2 q, float theta) {
    float c = cos(theta);
    float s = sin(theta);
    return vec2(q.x * c + q.y * s, -q.x * s + q.y * c);
}

// Inverse rotation about x: (Y, Z) turned by hf_rotate_pair.
vec3 hf_rotate_x(vec3 p, float theta) {
    vec2 r = hf_rotate_pair(vec2(p.y, p.z), theta);
    return vec3(p.x, r.x, r.y);
}

// Inverse rotation about y: (Z, X) turned by hf_rotate_pair.
vec3 hf_rotate_y(vec3 p, float theta) {
    vec2 r = hf_rotate_pair(vec2(p.z, p.x), theta);
    return vec3(r.y, p.y, r.x);
}

// Inverse rotation about z: (X, Y) turned by hf_rotate_pair.
vec3 hf_rotate_z(vec3 p, float theta) {
    vec2 r = hf_rotate_pair(vec2(p.x, p.y), theta);
    return vec3(r.x, r.y, p.z);
}

// Twist angle at `coord`: theta1 at c1, theta2 at c2, linear (and unclamped) in between.
float hf_twist_angle(float coord, float c1, float c2, float theta1, float theta2) {
    float t = hf_divide(coord - c1, c2 - c1);
    return (1.0 - t) * theta1 + t * theta2;
}

// Taper factor at `coord`: s1 below c1, s2 above c2, linear in between; 1 where it is ~0.
float hf_taper_scale(float coord, float c1, float c2, float s1, float s2) {
    float s = 0.0;
    if (coord < c1) {
        s = s1;
    } else if (coord > c2) {
        s = s2;
    } else {
        float t = hf_divide(coord - c1, c2 - c1);
        s = (1.0 - t) * s1 + t * s2;
    }
    return abs(s) < HF_EPS ? 1.0 : s;
}

// e_j of the space maps: p relative to the target's region of influence.
vec3 hf_space_map_e(vec3 p, vec3 target, vec3 delta, vec3 b) {
    vec3 scale = b * (1.0 + abs(delta));
    return vec3(hf_divide(p.x - target.x, scale.x),
                hf_divide(p.y - target.y, scale.y),
                hf_divide(p.z - target.z, scale.z));
}
