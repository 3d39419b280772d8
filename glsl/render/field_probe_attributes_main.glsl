// Attribute probe: four elements of the model's s at one sample point per fragment, s[u_first]
// to s[u_first + 3] (0 past its end). Compiled after "#version 450" and the GLSL of a model
// with s, which defines HF_S_LENGTH and float hf_model_attributes(vec3 p, out float s[...]).

// Texel (x, y) holds sample point x + y * width.
layout(binding = 0) uniform sampler2D u_points;
uniform int u_first;

layout(location = 0) out vec4 o_value;

void main() {
    vec3 p = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0).xyz;
    float s[HF_S_LENGTH];
    hf_model_attributes(p, s);
    vec4 elements = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
        if (u_first + i < HF_S_LENGTH) {
            elements[i] = s[u_first + i];
        }
    }
    o_value = elements;
}
