// Pass (c) of the GPU renderer: the pencil strokes, drawn as one quad per possible stroke.
// Compiled after "#version 450" and hash, stroke_rules, shading, megapixels and strokes.glsl.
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

// The segment and its grey, for stroke.frag.
layout(location = 0) flat out vec2 v_from;
layout(location = 1) flat out vec2 v_to;
layout(location = 2) flat out float v_grey;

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

    // Corner (gl_VertexID & 1, gl_VertexID >> 1) of the segment's rectangle, widened by the
    // half width and the margin along and across the stroke.
    float reach = k_stroke_half_width + k_quad_margin;
    vec2 direction = normalize(segment.to - segment.from);
    vec2 along = direction * reach;
    vec2 across = vec2(-direction.y, direction.x) * reach;
    vec2 end = ((gl_VertexID & 1) == 0) ? segment.from - along : segment.to + along;
    vec2 corner = end + (((gl_VertexID >> 1) == 0) ? -across : across);
    // Image pixel coordinates (y down) to the target's clip space; framebuffer row 0 is the
    // target's top row (trace.frag).
    gl_Position = vec4((corner - vec2(u_origin)) / u_target_size * 2.0 - 1.0, 0.0, 1.0);
}
