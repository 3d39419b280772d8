// Pencil strokes (docs/rendering.md, "Strokes"): the segments of each 8x8 block from its centre
// ray. C++ twin: host/cpu_reference/strokes.hpp / strokes.cpp (block_strokes). The ink a stroke
// leaves is drawn by stroke.vert / stroke.frag. Needs hash.glsl, stroke_rules.glsl and
// megapixels.glsl.

// Block width of the stroke styles.
const int k_stroke_block = 8;

// One pencil stroke in pixel coordinates (x right, y down from the top-left corner).
struct StrokeSegment {
    vec2 from;
    vec2 to;
    float grey; // 0 black .. 1 white
};

// --crosshatch: two cross strokes more in the blocks of 3.
uniform bool u_crosshatch;

// Number of strokes of a block (0..5): none without a centre hit, else Table 1's count for
// I = 64 E_block, and 2 cross strokes more for a block of 3 with u_crosshatch.
int block_stroke_count(MegaPixel block) {
    if (!block.has_centre) {
        return 0;
    }
    int count = strokes_for_black_count(black_count(64.0 * block.e));
    return (u_crosshatch && count == k_max_strokes) ? k_max_block_strokes : count;
}

// Stroke k (< block_stroke_count) of block (bx, by): centred on the block's particle k (cross
// strokes 3 and 4 on particles 0 and 1) when it has one, else at the block centre plus
// offset_k, along the block's direction (cross strokes across it), stroke_length long, grey
// 0.75 E_block.
StrokeSegment block_stroke(MegaPixel block, int bx, int by, int k, float stroke_length,
                           uint seed) {
    // The centre of pixel (n bx + n/2, n by + n/2): see host/cpu_reference/strokes.cpp.
    vec2 centre = vec2(float(k_stroke_block * bx) + 0.5 * float(k_stroke_block) + 0.5,
                       float(k_stroke_block * by) + 0.5 * float(k_stroke_block) + 0.5);
    vec2 along = (k >= k_max_strokes) ? vec2(-block.direction.y, block.direction.x)
                                      : block.direction;
    vec2 half_stroke = along * (0.5 * stroke_length);
    int particle = (k < k_max_strokes) ? k : k - k_max_strokes;
    vec2 mid = (particle < block.particle_count)
                   ? block.particles[particle]
                   : centre + stroke_offset(k, block.direction, uint(bx), uint(by), seed);
    StrokeSegment segment;
    segment.from = mid - half_stroke;
    segment.to = mid + half_stroke;
    segment.grey = stroke_grey(block.e);
    return segment;
}
