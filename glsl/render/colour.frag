// The colour pass of the GPU renderer, for a model whose object has s: every pixel's RGB from
// the composite's grey and the colour s[1..3] of the surface it shows (hf_model_attributes at
// its hit point), into an RGBA32F target. Compiled after "#version 450", the model's GLSL and
// camera.glsl. C++ twin: host/render/colour.cpp (surface_colour, pixel_colour).

// The composite's target: the grey picture, a byte value 0..255 per pixel.
layout(binding = 0) uniform sampler2D u_image;
// The pixel pass's surface target: (n, t) per pixel, t < 0 for a miss.
layout(binding = 1) uniform sampler2D u_surface;
// The image pixel of the targets' texel (0, 0) (trace.frag's u_origin).
uniform ivec2 u_origin;
// Whether the style is shaded (the colour lit) or draws ink (in u_ink_shade times the colour).
uniform bool u_shaded;
uniform float u_ink_shade;

layout(location = 0) out vec4 o_colour;

// s[1], s[2], s[3] at p clamped to [0, 1]; 0 for an element s does not have or that is NaN.
vec3 surface_colour(vec3 p) {
    float s[HF_S_LENGTH];
    hf_model_attributes(p, s);
    vec3 colour = vec3(0.0);
    for (int k = 0; k < 3 && k < HF_S_LENGTH; ++k) {
        colour[k] = isnan(s[k]) ? 0.0 : clamp(s[k], 0.0, 1.0);
    }
    return colour;
}

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float light = clamp(texelFetch(u_image, texel, 0).x, 0.0, 255.0) / 255.0;
    float t = texelFetch(u_surface, texel, 0).w;
    if (t < 0.0) {
        o_colour = vec4(vec3(light), 1.0);
        return;
    }
    vec2 pixel = vec2(texel + u_origin) + 0.5;
    Ray ray = ray_at(pixel.x, pixel.y);
    vec3 colour = surface_colour(ray.origin + ray.direction * t);
    vec3 ink = u_ink_shade * colour;
    o_colour = vec4(u_shaded ? light * colour : ink + light * (vec3(1.0) - ink), 1.0);
}
