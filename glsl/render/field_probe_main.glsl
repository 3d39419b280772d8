// Field probe: the value of hf_model at one sample point per fragment. Compiled after
// "#version 450" and a model's GLSL, which defines float hf_model(vec3 p).

// Texel (x, y) holds sample point x + y * width.
layout(binding = 0) uniform sampler2D u_points;

layout(location = 0) out float o_value;

void main() {
    vec3 p = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0).xyz;
    o_value = hf_model(p);
}
