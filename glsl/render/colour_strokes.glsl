// The colour stroke styles (colour-pencil, brush; docs/rendering.md, "Colour styles"): the local
// colour a stroke and a line take from the surface colour target, and the colour of a pixel from
// the colour strokes' ink. C++ twin: host/cpu_reference/colour_strokes.hpp (same names, same
// order). Needs hash.glsl, stroke_rules.glsl and pencil_colour.glsl.

// Side of the neighbourhood a line pixel off the surface looks for a colour in.
const int k_line_colour_reach = 2;

// The surface colour target's texel (RGB, a = hit) of image pixel `pixel`; the target's texel
// (0, 0) is image pixel `origin`. Clamped into the target (never needed for the pixels and
// strokes a window is drawn for: window_margin).
vec4 surface_colour_at(sampler2D target, ivec2 origin, ivec2 pixel) {
    return texelFetch(target, clamp(pixel - origin, ivec2(0), textureSize(target, 0) - 1), 0);
}

// The local colour of a stroke of block (bx, by) with midpoint `mid`: the surface colour of its
// midpoint's pixel (stroke_colour_pixel), else where that is a miss the block centre's pixel
// (8 bx + 4, 8 by + 4) clamped into the image, else `fallback` (--colour).
vec3 stroke_local_colour(sampler2D target, ivec2 origin, ivec2 image_size, vec2 mid, int bx,
                         int by, vec3 fallback) {
    vec4 at_mid = surface_colour_at(target, origin, stroke_colour_pixel(mid, image_size));
    if (at_mid.a > 0.5) {
        return at_mid.rgb;
    }
    ivec2 centre = clamp(ivec2(8 * bx + 4, 8 * by + 4), ivec2(0), image_size - 1);
    vec4 at_centre = surface_colour_at(target, origin, centre);
    return at_centre.a > 0.5 ? at_centre.rgb : fallback;
}

// The local colour of the line pixel at the target's `texel`: its own surface colour, else the
// first hit of its 5 x 5 neighbourhood (rows top to bottom, each left to right; texels outside the
// target skipped), else `fallback`.
vec3 line_local_colour(sampler2D target, ivec2 texel, vec3 fallback) {
    vec4 own = texelFetch(target, texel, 0);
    if (own.a > 0.5) {
        return own.rgb;
    }
    ivec2 size = textureSize(target, 0);
    for (int dy = -k_line_colour_reach; dy <= k_line_colour_reach; ++dy) {
        for (int dx = -k_line_colour_reach; dx <= k_line_colour_reach; ++dx) {
            ivec2 at = texel + ivec2(dx, dy);
            if (any(lessThan(at, ivec2(0))) || any(greaterThanEqual(at, size))) {
                continue;
            }
            vec4 near = texelFetch(target, at, 0);
            if (near.a > 0.5) {
                return near.rgb;
            }
        }
    }
    return fallback;
}

// The colour of a pixel of a colour stroke style: a line pixel in the contour shade of
// `line_local` (line_local_colour); else a pixel off the surface white paper; else the strokes'
// ink over it (1 where none), on the paper's tooth for the colour pencil (the brush's paint covers
// the grain).
vec3 colour_strokes_pixel(bool brush, bool hit, bool line, vec3 ink, vec3 line_local,
                          ivec2 pixel, uint seed) {
    if (line) {
        return contour_colour(line_local);
    }
    if (!hit) {
        return vec3(1.0);
    }
    return brush ? ink : pencil_on_paper(ink, paper_tooth(pixel, seed));
}
