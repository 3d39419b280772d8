// The surface colour pass of the GPU renderer, for a picture in colour (a model whose object has
// s, or a colour style): the colour of the surface every pixel shows, s[1..3] of
// hf_model_attributes at its hit point clamped to [0, 1], or u_colour where HF_UNIFORM_COLOUR is
// defined (a model without s), with alpha 1 on a hit and all 0 on a miss, into an RGBA32F
// target the passes after it read (strokes, colour). Compiled after "#version 450", the model's
// GLSL (or the define) and camera.glsl. C++ twin: host/render/colour.cpp (surface_colour).

// The pixel pass's surface target: (n, t) per pixel, t < 0 for a miss.
layout(binding = 0) uniform sampler2D u_surface;
// The image pixel of the targets' texel (0, 0) (trace.frag's u_origin).
uniform ivec2 u_origin;
// The colour of a surface of a model without s (RenderOptions::colour).
uniform vec3 u_colour;

layout(location = 0) out vec4 o_surface_colour;

// s[1], s[2], s[3] at p clamped to [0, 1]; 0 for an element s does not have or that is NaN.
vec3 surface_colour(vec3 p) {
#ifdef HF_UNIFORM_COLOUR
    return clamp(u_colour, 0.0, 1.0);
#else
    float s[HF_S_LENGTH];
    hf_model_attributes(p, s);
    vec3 colour = vec3(0.0);
    for (int k = 0; k < 3 && k < HF_S_LENGTH; ++k) {
        colour[k] = isnan(s[k]) ? 0.0 : clamp(s[k], 0.0, 1.0);
    }
    return colour;
#endif
}

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float t = texelFetch(u_surface, texel, 0).w;
    if (t < 0.0) {
        o_surface_colour = vec4(0.0);
        return;
    }
    vec2 pixel = vec2(texel + u_origin) + 0.5;
    Ray ray = ray_at(pixel.x, pixel.y);
    o_surface_colour = vec4(surface_colour(ray.origin + ray.direction * t), 1.0);
}
