// Interval probe: hf_model_interval over one box per fragment (docs/interval.md). Compiled after
// "#version 450" and a model's GLSL, which defines vec2 hf_model_interval(vec3, vec3).

// Texel (x, y) of each holds the box x + y * width: its minimum and maximum corners.
layout(binding = 0) uniform sampler2D u_box_min;
layout(binding = 1) uniform sampler2D u_box_max;

layout(location = 0) out vec2 o_interval;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    o_interval = hf_model_interval(texelFetch(u_box_min, texel, 0).xyz,
                                   texelFetch(u_box_max, texel, 0).xyz);
}
