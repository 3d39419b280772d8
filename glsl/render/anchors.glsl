// StrokeAnchor::Surface (docs/rendering.md, "Strokes"): the object-space cell a block's centre
// ray hits places and seeds its strokes. C++ twin: surface_anchor in
// host/cpu_reference/megapixels.cpp. Needs hash, camera, stroke_rules and megapixels.glsl.

// Side of the cells, k_cell_pixels D / (sqrt(3) max(W, H) zoom) (model units).
uniform float u_cell_size;

// Sets the key and anchor of block whose centre ray (image point `point`) hit p: the cell is
// (cx, cy, cz) = floor((p - box min) / cell + phase), key = hash(cx, cy, cz) >> 8, and the
// anchor is the image point of the cell's centre minus `point`, each axis clamped to
// +-k_anchor_reach.
void surface_anchor(vec3 p, vec2 point, inout MegaPixel block) {
    vec3 cell = floor((p - u_box_min) / u_cell_size + k_cell_phase);
    ivec3 c = ivec3(cell);
    block.has_key = true;
    block.key = hash(uint(c.x), uint(c.y), uint(c.z)) >> 8u;
    vec3 centre = u_box_min + (cell - k_cell_phase + 0.5) * u_cell_size;
    block.anchor = clamp(image_point(centre) - point, -k_anchor_reach, k_anchor_reach);
}
