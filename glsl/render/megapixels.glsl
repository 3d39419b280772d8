// Mega-pixels (docs/rendering.md, "Pixels and mega-pixels"): one ray through each n x n block's
// centre gives the block's E and stroke direction. C++ twin: host/cpu_reference/megapixels.hpp
// / megapixels.cpp. Needs shading.glsl and stroke_rules.glsl.
//
// The mega-pixel target holds one RGBA32F texel per block, block (bx, by) at texel (bx, by):
// (E, direction.x, direction.y, counts), counts = the centre ray's field evaluations + 16384 *
// its interval evaluations (at most 1023 counted, so that the sum stays exact in a float). A
// block without a centre hit has direction (0, 0); every other direction is a unit vector. The
// target's second and third attachments hold the particles (encode_particles;
// StrokeAnchor::Surface): (particle 0, particle 1) and (particle 2, particle count, w), w the
// grid index + 1 a centre ray cut short goes on from in a resumed draw (trace.frag), else 0.

// u_stroke_direction: the values of enum class StrokeDirection; u_stroke_anchor: StrokeAnchor.
const int k_direction_paper = 0;
const int k_direction_form = 1;
const int k_anchor_screen = 0;
const int k_anchor_surface = 1;
uniform int u_stroke_direction;
uniform int u_stroke_anchor;
// k_direction_form: the unit screen direction of --hatch-angle (hatch_screen_direction).
uniform vec2 u_hatch_direction;

// What a block's centre ray found.
struct MegaPixel {
    // The centre ray hit the surface (a miss or a cut hit leaves the block without one).
    bool has_centre;
    float e;
    // Unit screen stroke direction (x right, y down).
    vec2 direction;
    // StrokeAnchor::Surface: image points of the (up to 3) surface particles the block owns,
    // lowest rank first, and how many (0 to 3); none otherwise.
    vec2 particles[3];
    int particle_count;
};

// A block without a centre hit.
MegaPixel no_megapixel() {
    return MegaPixel(false, 0.0, vec2(1.0, 0.0), vec2[3](vec2(0.0), vec2(0.0), vec2(0.0)), 0);
}

// The image point of block (bx, by)'s centre ray: (n bx + n/2, n by + n/2).
vec2 megapixel_centre(int n, int bx, int by) {
    float half_block = 0.5 * float(n);
    return vec2(float(n * bx) + half_block, float(n * by) + half_block);
}

// The block that centre ray `centre` found (shade_megapixel without the tracing); right and up
// are the camera's view frame.
MegaPixel megapixel_from_centre(RaySample centre, vec3 right, vec3 up) {
    MegaPixel block = no_megapixel();
    if (!centre.hit || centre.cut) {
        return block;
    }
    block.has_centre = true;
    block.e = centre.e;
    block.direction = (u_stroke_direction == k_direction_form)
                          ? form_direction(centre.v, centre.n, right, up, u_hatch_direction)
                          : stroke_direction(centre.v, centre.n, right, up);
    return block;
}

// The texel of the mega-pixel target for block and its centre ray's field and interval
// evaluations.
vec4 encode_megapixel(MegaPixel block, int evaluations, int intervals) {
    vec2 direction = block.has_centre ? block.direction : vec2(0.0);
    return vec4(block.e, direction, float(evaluations) + 16384.0 * float(min(intervals, 1023)));
}

// The field and interval evaluations a texel of the mega-pixel target counts.
ivec2 megapixel_counts(vec4 texel) {
    int intervals = int(floor(texel.w / 16384.0));
    return ivec2(int(texel.w) - 16384 * intervals, intervals);
}

// The block stored in a texel of the mega-pixel target.
MegaPixel decode_megapixel(vec4 texel) {
    if (texel.yz == vec2(0.0)) {
        return no_megapixel();
    }
    MegaPixel block = no_megapixel();
    block.has_centre = true;
    block.e = texel.x;
    block.direction = texel.yz;
    return block;
}

// The second and third attachments' texels of block.
vec4 encode_particles_01(MegaPixel block) {
    return vec4(block.particles[0], block.particles[1]);
}
vec4 encode_particles_2(MegaPixel block) {
    return vec4(block.particles[2], float(block.particle_count), 0.0);
}

// Sets the particles of block from its second and third attachments' texels.
void decode_particles(inout MegaPixel block, vec4 texel_01, vec4 texel_2) {
    block.particles[0] = texel_01.xy;
    block.particles[1] = texel_01.zw;
    block.particles[2] = texel_2.xy;
    block.particle_count = int(texel_2.z);
}
