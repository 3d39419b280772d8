// Step sizes of the search for the first t with f >= 0 along a ray (docs/rendering.md,
// "Marching"). C++ twin: host/cpu_reference/marching.hpp / marching.cpp. The loop itself
// (march_ray and bisect_hit there) is trace_ray in trace.frag, where every field evaluation of a
// ray shares one hf_model call.

// Most field evaluations of the stepping loop of one ray (the start evaluation included).
const int k_max_steps = 8192;
// Bisections of the last step once the sign changed.
const int k_bisections = 12;

// u_marching: the values of enum class Marching.
const int k_marching_adaptive = 0;
const int k_marching_lipschitz = 1;

// Step sizes and the marching method of one render (struct MarchSettings).
uniform int u_marching;
uniform float u_lipschitz;
uniform float u_h_min; // D / 4096
uniform float u_h_max; // D / 128 (adaptive only)

// Adaptive step from the current value f and slope estimate g:
// (g > 0) ? clamp(0.5 |f| / g, h_min, h_max) : h_max; h_min when f failed (f_ok false).
float adaptive_step(float f, bool f_ok, float g) {
    if (!f_ok) {
        return u_h_min;
    }
    if (g > 0.0) {
        return clamp(0.5 * abs(f) / g, u_h_min, u_h_max);
    }
    return u_h_max;
}

// The paper's step max(|f| / L, h_min); h_min when f failed (f_ok false).
float lipschitz_step(float f, bool f_ok) {
    if (!f_ok) {
        return u_h_min;
    }
    return max(abs(f) / u_lipschitz, u_h_min);
}
