// Pass (c) of the GPU renderer: the pencil strokes, drawn as one quad per possible stroke, and
// with k_colour_strokes the colour stroke pass of colour-pencil and brush (colour_stroke.frag).
// Compiled after "#version 450", "const bool k_colour_strokes = <pass>;" (the colour stroke
// pass; a program each, since llvmpipe runs every side of a branch, so the grey strokes would
// pay for the colour ones), and hash, stroke_rules, shading, megapixels, strokes,
// pencil_colour, brush and colour_strokes.glsl.
// Drawn with glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, blocks * k_max_block_strokes) and
// an empty vertex array: instance b * k_max_block_strokes + k is stroke k of block b (row-major). A
// stroke the block does not have is moved outside the clip volume, so nothing is drawn for it.

layout(binding = 0) uniform sampler2D u_megapixels;
// The mega-pixel target's second and third attachments: the particles (megapixels.glsl).
layout(binding = 1) uniform sampler2D u_particles_01;
layout(binding = 2) uniform sampler2D u_particles_2;
// Width and height of the ink target, in pixels, and the image pixel of its texel (0, 0)
// (trace.frag's u_origin): the mega-pixel target's texel (0, 0) is block u_origin / 8.
uniform vec2 u_target_size;
uniform ivec2 u_origin;
uniform float u_stroke_length;
uniform uint u_seed;
// The colour stroke pass: each stroke's pencil from the surface colour target (the image pixel
// u_origin at its texel (0, 0)) of the u_image_size image, u_colour where it has none; with
// u_brush the brush's shapes.
uniform bool u_brush;
uniform ivec2 u_image_size;
uniform vec3 u_colour;
layout(binding = 3) uniform sampler2D u_surface_colour;

// The segment and its grey, for stroke.frag.
layout(location = 0) flat out vec2 v_from;
layout(location = 1) flat out vec2 v_to;
layout(location = 2) flat out float v_grey;
// The colour stroke pass: the stroke's pencil, and the brush's shape (width, rise, taper).
layout(location = 3) flat out vec3 v_pencil;
layout(location = 4) flat out vec3 v_shape;

// How far the quad reaches beyond the inked band on every side (pixels), so that every pixel
// whose centre is within k_stroke_half_width of the segment is rasterised.
const float k_quad_margin = 1.0;

void main() {
    int block_index = gl_InstanceID / k_max_block_strokes;
    int k = gl_InstanceID % k_max_block_strokes;
    int blocks_x = textureSize(u_megapixels, 0).x;
    int bx = block_index % blocks_x;
    int by = block_index / blocks_x;
    MegaPixel block = decode_megapixel(texelFetch(u_megapixels, ivec2(bx, by), 0));
    decode_particles(block, texelFetch(u_particles_01, ivec2(bx, by), 0),
                     texelFetch(u_particles_2, ivec2(bx, by), 0));
    if (k >= block_stroke_count(block)) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
        return;
    }
    ivec2 image_block = ivec2(bx, by) + u_origin / k_stroke_block;
    StrokeSegment segment =
        block_stroke(block, image_block.x, image_block.y, k, u_stroke_length, u_seed);
    v_from = segment.from;
    v_to = segment.to;
    v_grey = segment.grey;
    v_pencil = vec3(1.0);
    v_shape = vec3(0.0);
    float half_width = k_stroke_half_width;
    if (k_colour_strokes) {
        vec3 local = stroke_local_colour(u_surface_colour, u_origin, u_image_size,
                                         0.5 * (segment.from + segment.to), image_block.x,
                                         image_block.y, u_colour);
        v_pencil = pencil_colour(local, k);
        if (u_brush) {
            BrushShape shape = brush_shape(uint(image_block.x), uint(image_block.y), k, u_seed);
            v_shape = vec3(shape.width, shape.rise, shape.taper);
            half_width = shape.width;
        }
    }

    // Corner (gl_VertexID & 1, gl_VertexID >> 1) of the segment's rectangle, widened by the
    // half width (the brush's widest) and the margin along and across the stroke.
    float reach = half_width + k_quad_margin;
    vec2 direction = normalize(segment.to - segment.from);
    vec2 along = direction * reach;
    vec2 across = vec2(-direction.y, direction.x) * reach;
    vec2 end = ((gl_VertexID & 1) == 0) ? segment.from - along : segment.to + along;
    vec2 corner = end + (((gl_VertexID >> 1) == 0) ? -across : across);
    // Image pixel coordinates (y down) to the target's clip space; framebuffer row 0 is the
    // target's top row (trace.frag).
    gl_Position = vec4((corner - vec2(u_origin)) / u_target_size * 2.0 - 1.0, 0.0, 1.0);
}
