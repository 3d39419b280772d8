// The colour pass of the GPU renderer, for a picture in colour: every pixel's RGB from the
// composite's grey and the colour of the surface it shows (the surface colour pass's target),
// into an RGBA32F target; for the colour stroke styles (colour-pencil, brush) from their colour
// ink instead (colour_strokes.glsl), for watercolour its wash (watercolour.glsl). Compiled after
// "#version 450" and hash, camera, stroke_rules, pencil_colour, colour_strokes and
// watercolour.glsl (which declares the surface colour target u_surface_colour on unit 1, the
// pixel pass's surface target on unit 2, u_origin and u_seed). C++ twins:
// host/render/colour.cpp (pixel_colour), host/cpu_reference/colour_strokes.cpp
// (colour_strokes_pixel), host/render/watercolour.cpp and host/cpu_reference/cpu_renderer.cpp
// (colour_pass).

// The composite's target: the grey picture, a byte value 0..255 per pixel.
layout(binding = 0) uniform sampler2D u_image;
// Whether the grey style is shaded (the colour lit) or draws ink (in u_ink_shade times the
// colour).
uniform bool u_shaded;
uniform float u_ink_shade;
// Style::Watercolour: every pixel's wash (watercolour.glsl).
uniform bool u_watercolour;
// The colour stroke styles: the colour stroke pass's target (colour_stroke.frag), the line pass's
// target (--lines contour) and the pixel pass's target (its silhouette class, --lines paper);
// and --colour (u_origin and u_seed, the paper grain's, are watercolour.glsl's).
uniform bool u_colour_strokes;
uniform bool u_brush;
uniform bool u_lines_contour;
uniform vec3 u_colour;
layout(binding = 3) uniform sampler2D u_colour_ink;
layout(binding = 4) uniform sampler2D u_line_mask;
layout(binding = 5) uniform sampler2D u_pixels;
// styles.glsl's k_class_silhouette, of a pixel texel's class ((int(x) / 256) % 4).
const int k_silhouette_class = 1;

layout(location = 0) out vec4 o_colour;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    float light = clamp(texelFetch(u_image, texel, 0).x, 0.0, 255.0) / 255.0;
    if (u_watercolour) {
        o_colour = vec4(watercolour_texel(u_image, texel), 1.0);
        return;
    }
    vec4 surface = texelFetch(u_surface_colour, texel, 0);
    if (u_colour_strokes) {
        bool line = u_lines_contour
                        ? texelFetch(u_line_mask, texel, 0).x > 0.5
                        : (int(texelFetch(u_pixels, texel, 0).x) / 256) % 4 == k_silhouette_class;
        vec3 line_local = line ? line_local_colour(u_surface_colour, texel, u_colour) : vec3(0.0);
        o_colour = vec4(colour_strokes_pixel(u_brush, surface.a > 0.5, line,
                                             texelFetch(u_colour_ink, texel, 0).rgb, line_local,
                                             texel + u_origin, u_seed),
                        1.0);
        return;
    }
    if (surface.a < 0.5) {
        o_colour = vec4(vec3(light), 1.0);
        return;
    }
    vec3 ink = u_ink_shade * surface.rgb;
    o_colour = vec4(u_shaded ? light * surface.rgb : ink + light * (vec3(1.0) - ink), 1.0);
}
