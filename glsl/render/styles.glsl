// Grey of one pixel in each style (docs/rendering.md, "Styles"); strokes are inked afterwards
// (strokes.glsl, composite.frag). C++ twin: host/cpu_reference/styles.hpp / styles.cpp.
// Needs hash.glsl, bayer.glsl, shading.glsl and megapixels.glsl.

// u_style: the values of enum class Style.
const int k_style_shaded = 0;
const int k_style_silhouette = 1;
const int k_style_dither8 = 2;
const int k_style_dither4 = 3;
const int k_style_random = 4;
const int k_style_strokes = 5;

// What a pixel shows (in the pixel target's texels, the composite's input).
const int k_class_background = 0;
const int k_class_silhouette = 1;
const int k_class_interior = 2;

// Greys are bytes, 0 black .. 255 white.
const int k_white = 255;
const int k_black = 0;

uniform int u_style;
// u_lines: the values of enum class Lines. With k_lines_contour the pixel pass marks no
// silhouette; the line pass (lines.frag) draws the lines and the composite inks them.
const int k_lines_paper = 0;
const int k_lines_contour = 1;
uniform int u_lines;
// Random dithering range R.
uniform float u_variation;
uniform uint u_seed;

// 255 * grey rounded half up, clamped to 0..255 (grey 0 black .. 1 white).
int grey_byte(float grey) {
    return int(clamp(floor(255.0 * grey + 0.5), 0.0, 255.0));
}

// E that dithers pixel: the block's E when its centre ray hit, else the pixel's own.
float dither_light(RaySample pixel, MegaPixel block) {
    return block.has_centre ? block.e : pixel.e;
}

// Ordered dithering with D(n): black where D[row][col] > n^2 E.
int dither_grey(int n, int row, int col, float e) {
    float intensity = float(n * n) * e;
    return float(bayer_value(n, row, col)) > intensity ? k_black : k_white;
}

// Random dithering: black where D8[row][col] + R (2 hash01(i, j, seed) - 1) > 64 E.
int random_grey(int i, int j, float e, float variation, uint seed) {
    float u = hash01(uint(i), uint(j), seed);
    float d = float(bayer_value(8, j % 8, i % 8));
    return d + variation * (2.0 * u - 1.0) > 64.0 * e ? k_black : k_white;
}

// Grey of pixel (i, j) with sample pixel in block block (ignored by shaded and silhouette):
// background white, silhouette black (not in shaded), interior by style (strokes: white).
int pixel_grey(RaySample pixel, MegaPixel block, int i, int j) {
    if (!pixel.hit) {
        return k_white;
    }
    if (u_style == k_style_shaded) {
        return grey_byte(pixel.e);
    }
    if (pixel.silhouette) {
        return k_black;
    }
    switch (u_style) {
    case k_style_dither8:
        return dither_grey(8, j % 8, i % 8, dither_light(pixel, block));
    case k_style_dither4:
        return dither_grey(4, j % 4, i % 4, dither_light(pixel, block));
    case k_style_random:
        return random_grey(i, j, dither_light(pixel, block), u_variation, u_seed);
    }
    return k_white;
}

// The class of a pixel with sample pixel.
int pixel_class(RaySample pixel) {
    if (!pixel.hit) {
        return k_class_background;
    }
    return pixel.silhouette ? k_class_silhouette : k_class_interior;
}

// The pixel target's texel: (grey + 256 class + 1024 status, steps, field evaluations,
// interval evaluations), status how the ray's search ended (trace.frag's k_status_*); all
// exact in a float.
vec4 encode_pixel(int grey, int pixel_class, int status, int steps, int evaluations,
                  int intervals) {
    return vec4(float(grey + 256 * pixel_class + 1024 * status), float(steps), float(evaluations),
                float(intervals));
}

// The grey byte of a pixel texel.
int texel_grey(vec4 texel) {
    return int(texel.x) % 256;
}

// The class of a pixel texel.
int texel_class(vec4 texel) {
    return (int(texel.x) / 256) % 4;
}

// How the search of a pixel texel's ray ended (trace.frag's k_status_*).
int texel_status(vec4 texel) {
    return int(texel.x) / 1024;
}
