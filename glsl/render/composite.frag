// The last pass of the GPU renderer: the final grey of every pixel, a byte value 0..255 in an
// R32F W x H target (row 0 at the top, as trace.frag). The strokes style inks its interior
// pixels with the ink target; background and silhouette pixels keep the pixel pass's grey, and
// every other style is the pixel pass's grey. With --lines contour every style but shaded
// draws the line pass's pixels black. Compiled after "#version 450" and hash, bayer,
// shading, stroke_rules, megapixels and styles.glsl.

// The pixel pass's target (styles.glsl's encode_pixel).
layout(binding = 0) uniform sampler2D u_pixels;
// The stroke pass's target: darkest ink grey 0..1 per pixel, 1 where no stroke passed.
layout(binding = 1) uniform sampler2D u_ink;
// The line pass's target: 1 on a line, else 0 (bound but not read with --lines paper).
layout(binding = 2) uniform sampler2D u_line_mask;

layout(location = 0) out float o_grey;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 texel = texelFetch(u_pixels, pixel, 0);
    float grey = float(texel_grey(texel));
    if (u_style == k_style_strokes && texel_class(texel) == k_class_interior) {
        grey = float(grey_byte(texelFetch(u_ink, pixel, 0).x));
    }
    if (u_lines == k_lines_contour && u_style != k_style_shaded &&
        texelFetch(u_line_mask, pixel, 0).x > 0.5) {
        grey = float(k_black);
    }
    o_grey = grey;
}
