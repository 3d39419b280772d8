// Shading quantities at a hit (docs/rendering.md): outward normal and silhouette test, and what
// one ray found. C++ twin: host/cpu_reference/shading.hpp / shading.cpp (trace_ray, which
// evaluates the field, is in trace.frag).

// Silhouette when |cos(n, v)| < u_threshold.
uniform float u_threshold;
// Central-difference step e = D * 2^-13.
uniform float u_gradient_step;

// One ray's answer.
struct RaySample {
    bool hit;
    bool cut;
    // Hit point, ray direction and unit outward normal.
    vec3 p;
    vec3 v;
    vec3 n;
    // Light E in [0, 1] at the hit.
    float e;
    bool silhouette;
    // Field evaluations of the marching (docs: "steps").
    int steps;
    // Every field evaluation of the ray: steps plus the six of the gradient (for --stats).
    int evaluations;
    // Ray parameter of the hit (t of o + t v); -1 for a miss.
    float t;
    // Interval evaluations of the marching.
    int intervals;
};

// Outward unit normal -normalize(grad); -v when the gradient is zero or failed (grad_ok false).
vec3 surface_normal(vec3 grad, bool grad_ok, vec3 v) {
    float len = length(grad);
    if (!grad_ok || isnan(len) || len == 0.0) {
        return -v;
    }
    return -grad / len;
}

// |dot(n, v)| < threshold.
bool is_silhouette(vec3 n, vec3 v, float threshold) {
    return abs(dot(n, v)) < threshold;
}
