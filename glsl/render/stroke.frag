// Pass (c) of the GPU renderer: inks the pixels of one stroke (stroke.vert) into the ink target,
// an R32F W x H texture cleared to 1 (white) and blended with GL_MIN, so the darkest stroke
// wins. Compiled after "#version 450" and hash and stroke_rules.glsl.

layout(location = 0) flat in vec2 v_from;
layout(location = 1) flat in vec2 v_to;
layout(location = 2) flat in float v_grey;

layout(location = 0) out float o_ink;

// The image pixel of the target's texel (0, 0) (stroke.vert).
uniform ivec2 u_origin;

void main() {
    // gl_FragCoord.xy + u_origin is the pixel centre (i + 0.5, j + 0.5) in image coordinates.
    if (segment_distance(gl_FragCoord.xy + vec2(u_origin), v_from, v_to) >= k_stroke_half_width) {
        discard;
    }
    o_ink = v_grey;
}
