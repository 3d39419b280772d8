// Mega-pixels (docs/rendering.md, "Pixels and mega-pixels"): one ray through each n x n block's
// centre gives the block's E and stroke direction. C++ twin: host/cpu_reference/megapixels.hpp
// / megapixels.cpp. Needs shading.glsl and stroke_rules.glsl.
//
// The mega-pixel target holds one RGBA32F texel per block, block (bx, by) at texel (bx, by):
// (E, direction.x, direction.y, field evaluations of the centre ray). A block without a centre
// hit has direction (0, 0); every other direction is a unit vector.

// What a block's centre ray found.
struct MegaPixel {
    // The centre ray hit the surface (a miss or a cut hit leaves the block without one).
    bool has_centre;
    float e;
    // Unit screen stroke direction (x right, y down).
    vec2 direction;
};

// The image point of block (bx, by)'s centre ray: (n bx + n/2, n by + n/2).
vec2 megapixel_centre(int n, int bx, int by) {
    float half_block = 0.5 * float(n);
    return vec2(float(n * bx) + half_block, float(n * by) + half_block);
}

// The block that centre ray `centre` found (shade_megapixel without the tracing); right and up
// are the camera's view frame.
MegaPixel megapixel_from_centre(RaySample centre, vec3 right, vec3 up) {
    MegaPixel block = MegaPixel(false, 0.0, vec2(1.0, 0.0));
    if (!centre.hit || centre.cut) {
        return block;
    }
    block.has_centre = true;
    block.e = centre.e;
    block.direction = stroke_direction(centre.v, centre.n, right, up);
    return block;
}

// The texel of the mega-pixel target for block and its centre ray's field evaluations.
vec4 encode_megapixel(MegaPixel block, int evaluations) {
    vec2 direction = block.has_centre ? block.direction : vec2(0.0);
    return vec4(block.e, direction, float(evaluations));
}

// The block stored in a texel of the mega-pixel target.
MegaPixel decode_megapixel(vec4 texel) {
    if (texel.yz == vec2(0.0)) {
        return MegaPixel(false, 0.0, vec2(1.0, 0.0));
    }
    return MegaPixel(true, texel.x, texel.yz);
}
