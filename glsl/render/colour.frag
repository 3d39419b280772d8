// The colour pass of the GPU renderer, for a picture in colour: every pixel's RGB from the
// composite's grey and the colour of the surface it shows (the surface colour pass's target),
// into an RGBA32F target. Compiled after "#version 450", hash.glsl, camera.glsl and
// watercolour.glsl (which declares the surface colour target, u_surface_colour on unit 1). C++
// twin: host/render/colour.cpp (pixel_colour) and host/cpu_reference/cpu_renderer.cpp
// (colour_pass).

// The composite's target: the grey picture, a byte value 0..255 per pixel.
layout(binding = 0) uniform sampler2D u_image;
// Whether the grey style is shaded (the colour lit) or draws ink (in u_ink_shade times the
// colour).
uniform bool u_shaded;
uniform float u_ink_shade;
// Style::Watercolour: every pixel's wash (watercolour.glsl).
uniform bool u_watercolour;

layout(location = 0) out vec4 o_colour;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float light = clamp(texelFetch(u_image, texel, 0).x, 0.0, 255.0) / 255.0;
    if (u_watercolour) {
        o_colour = vec4(watercolour_texel(u_image, texel), 1.0);
        return;
    }
    vec4 surface = texelFetch(u_surface_colour, texel, 0);
    if (surface.a < 0.5) {
        o_colour = vec4(vec3(light), 1.0);
        return;
    }
    vec3 ink = u_ink_shade * surface.rgb;
    o_colour = vec4(u_shaded ? light * surface.rgb : ink + light * (vec3(1.0) - ink), 1.0);
}
