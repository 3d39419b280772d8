// StrokeAnchor::Surface (docs/rendering.md, "Strokes"): stroke particles fixed in object space,
// one per cell, that the blocks own by where they land on screen. C++ twin: select_particles
// in host/cpu_reference/megapixels.cpp. Needs hash, camera, stroke_rules, megapixels and
// styles.glsl (u_seed).

// Side of the particle cells, k_particle_pixels D / (sqrt(3) max(W, H) zoom) (model units).
uniform float u_particle_size;

// The particles of block (bx, by) (8x8) whose centre ray hit p with unit outward normal n along
// v: every cell of side u_particle_size holds one particle at a hashed point; those within
// half a cell of the tangent plane at p, moved onto it, whose image point lies in the block,
// are the block's; it keeps the 3 of lowest rank.
void select_particles(vec3 p, vec3 n, vec3 v, int bx, int by, inout MegaPixel block) {
    float size = u_particle_size;
    vec3 g = (p - u_box_min) / size + k_cell_phase;
    vec3 an = abs(n);
    int w = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    int ua = (w + 1) % 3;
    int va = (w + 2) % 3;
    float footprint = u_perspective
                          ? dot(p - u_eye, u_forward) * 2.0 * u_tan_half_fov / float(u_height)
                          : u_pixel_size;
    float reach =
        k_block_half_diagonal * footprint / max(abs(dot(n, v)), k_min_particle_facing);
    int radius = min(int(ceil(reach / size)), k_max_particle_radius);
    ivec3 base = ivec3(floor(g));
    float ranks[3] = float[3](2.0, 2.0, 2.0);
    int owned = 0;
    for (int du = -radius; du <= radius; ++du) {
        for (int dv = -radius; dv <= radius; ++dv) {
            ivec3 column = base;
            column[ua] += du;
            column[va] += dv;
            // Where the tangent plane crosses the middle of the column.
            float mu = float(column[ua]) + 0.5 - g[ua];
            float mv = float(column[va]) + 0.5 - g[va];
            float wc = g[w] - (n[ua] * mu + n[va] * mv) / n[w];
            int w0 = int(floor(wc));
            for (int dw = -1; dw <= 1; ++dw) {
                ivec3 cell = column;
                cell[w] = w0 + dw;
                uint key = hash(uint(cell.x), uint(cell.y), uint(cell.z));
                vec3 jitter = vec3(hash01(key, 1u, u_seed), hash01(key, 2u, u_seed),
                                   hash01(key, 3u, u_seed));
                vec3 x = u_box_min + (vec3(cell) - k_cell_phase + jitter) * size;
                float h = dot(n, x - p);
                if (abs(h) >= 0.5 * size) {
                    continue;
                }
                vec2 q = image_point(x - n * h);
                if (int(floor(q.x / 8.0)) != bx || int(floor(q.y / 8.0)) != by) {
                    continue;
                }
                ++owned;
                float rank = hash01(key, 4u, u_seed);
                for (int s = 0; s < 3; ++s) {
                    if (rank < ranks[s]) {
                        float r = ranks[s];
                        ranks[s] = rank;
                        rank = r;
                        vec2 t = block.particles[s];
                        block.particles[s] = q;
                        q = t;
                    }
                }
            }
        }
    }
    block.particle_count = min(owned, 3);
}
