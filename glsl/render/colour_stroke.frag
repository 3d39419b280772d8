// The colour stroke pass of the GPU renderer (colour-pencil, brush): inks the pixels of one
// stroke (stroke.vert with k_colour_strokes) in its colour into the colour ink target, an RGBA32F
// texture cleared to 1 and blended with GL_MIN per channel, so strokes of different colours that
// cross mix subtractively; alpha 0 where a stroke passed. Compiled after "#version 450" and
// hash, stroke_rules, pencil_colour and brush.glsl. C++ twin:
// host/cpu_reference/colour_strokes.cpp (colour_stroke_ink).

layout(location = 0) flat in vec2 v_from;
layout(location = 1) flat in vec2 v_to;
layout(location = 2) flat in float v_grey;
layout(location = 3) flat in vec3 v_pencil;
layout(location = 4) flat in vec3 v_shape;

layout(location = 0) out vec4 o_ink;

// The image pixel of the target's texel (0, 0) (stroke.vert).
uniform ivec2 u_origin;
// Brush strokes (brush.glsl) instead of the pencil's.
uniform bool u_brush;

void main() {
    // gl_FragCoord.xy + u_origin is the pixel centre (i + 0.5, j + 0.5) in image coordinates.
    vec2 q = gl_FragCoord.xy + vec2(u_origin);
    float pressure = stroke_pressure(v_grey);
    if (u_brush) {
        BrushShape shape = BrushShape(v_shape.x, v_shape.y, v_shape.z);
        float u;
        if (!brush_covers(q, v_from, v_to, shape, u)) {
            discard;
        }
        pressure = brush_pressure(shape, pressure, u);
    } else if (segment_distance(q, v_from, v_to) >= k_stroke_half_width) {
        discard;
    }
    o_ink = vec4(stroke_rgb(v_pencil, pressure), 0.0);
}
