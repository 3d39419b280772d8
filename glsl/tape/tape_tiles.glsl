// Per-tile tapes (docs/tape.md, "Per-tile tapes"): the model's tape simplified over the box of
// each tile's rays (host/render/tile_tapes.cpp), appended to the whole tape in the tape buffer.
// trace.frag picks the tile's part for the marching (only the sign matters there) and the
// whole tape for normals. Needs tape_buffer.glsl.

#define HF_TAPE_TILES 1

// Per tile, row by row: (first instruction, instruction count, field slot, 0).
layout(std430, binding = HF_TAPE_TILES_BINDING) readonly buffer HfTapeTiles {
    uvec4 hf_tape_tiles[];
};

// Tiles are u_tape_tile_size pixels on a side from the window's top-left pixel, u_tape_tiles_x
// a row; u_tape_tile_size 0: no tile tapes (the whole tape everywhere).
uniform int u_tape_tile_size;
uniform int u_tape_tiles_x;
uniform int u_tape_tiles_y;

// The whole tape from here on.
void hf_tape_use_whole() {
    hf_tape_start = 0u;
    hf_tape_length = HF_TAPE_WHOLE;
    hf_tape_field = HF_TAPE_WHOLE;
}

// The tape of the tile holding window pixel `pixel` from here on.
void hf_tape_use_tile(ivec2 pixel) {
    if (u_tape_tile_size <= 0) {
        hf_tape_use_whole();
        return;
    }
    ivec2 tile =
        clamp(pixel / u_tape_tile_size, ivec2(0), ivec2(u_tape_tiles_x, u_tape_tiles_y) - 1);
    uvec4 entry = hf_tape_tiles[tile.y * u_tape_tiles_x + tile.x];
    hf_tape_start = entry.x;
    hf_tape_length = entry.y;
    hf_tape_field = entry.z;
}
