// Light at a surface point (docs/rendering.md, "Shading quantities at a hit p").
// C++ twin: host/render/lighting.hpp (same names, same order). The host places the lights in
// world coordinates (light_world, make_lights) and uploads them as these uniforms.

// The sub light's share of what the main light leaves dark.
const float k_sub_light_weight = 0.5;

// The two point lights of a render in world coordinates (struct Lights).
uniform vec3 u_light_main;
uniform bool u_light_has_sub;
uniform vec3 u_light_sub;

// max(0, cos) between the unit normal n and the direction from p to the point light l.
float lambert(vec3 n, vec3 p, vec3 l) {
    return max(0.0, dot(n, normalize(l - p)));
}

// E in [0, 1] at point p with unit outward normal n: E_main without a sub light, else
// E_main + (1 - E_main) * 0.5 * E_sub.
float light_intensity(vec3 n, vec3 p) {
    float e_main = lambert(n, p, u_light_main);
    if (!u_light_has_sub) {
        return e_main;
    }
    float e_sub = lambert(n, p, u_light_sub);
    return e_main + (1.0 - e_main) * k_sub_light_weight * e_sub;
}
