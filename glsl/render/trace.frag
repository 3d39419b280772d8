// Passes (a) to (c) of the GPU renderer (host/render/gpu_passes/): one tile or one ray per
// fragment. Compiled after "#version 450", the model's GLSL (float hf_model(vec3 p),
// vec2 hf_model_interval(vec3 box_min, vec3 box_max), bool hf_failed) and hash, bayer, camera,
// lighting, stroke_rules, marching, shading, megapixels, styles and particles.glsl.
//
// u_pass 2, the tile pass (interval marching only): fragment (tx, ty) of a ceil(W/4) x ceil(H/4)
// target runs tile (tx, ty)'s descent and writes (depth, empty, interval evaluations, 0).
// u_pass 0, the mega-pixel pass: fragment (bx, by) of a ceil(W/n) x ceil(H/n) target traces
// block (bx, by)'s centre ray and writes its texel to output 0 and its particles to outputs 1 and 2
// (megapixels.glsl).
// u_pass 1, the pixel pass: fragment (i, j) of a W x H target traces pixel (i, j)'s ray and
// writes encode_pixel(grey byte, class, status, steps, field and interval evaluations) to
// output 0 and the surface texel (unit outward normal, ray parameter t of the hit; t = -1 for a
// miss) to output 1, which the line pass reads (edges.glsl); styles that dither read the
// block's texel from the mega-pixel target. The tile and mega-pixel targets have a second
// attachment as well, so that the three passes draw into the same formats and llvmpipe
// compiles one shader variant.
// Rays of the interval marching start where their tile's bound lets them (u_tiles).
// Targets are stored top row first: fragment row j is image row j (y down), so no flip is
// needed anywhere and the read-back is already in PNG order.

const int k_pass_megapixels = 0;
const int k_pass_pixels = 1;
const int k_pass_tiles = 2;

uniform int u_pass;
// Mega-pixel width n of the style (8; 4 for dither4).
uniform int u_block;
// The image pixel of the targets' texel (0, 0): a render of part of the image (a poster's
// tile) draws targets of its window only, whose corner is a multiple of 8
// (host/render/image_region.hpp). Rays, tiles and blocks are those of the whole image.
uniform ivec2 u_origin;

layout(binding = 0) uniform sampler2D u_megapixels;
layout(binding = 1) uniform sampler2D u_tiles;

// Resumed draws (gpu_passes/resumed_draws.cpp) of the mega-pixel and pixel pass: with u_resume
// 1, the pass continues the rays the previous draw cut short, from copies of its first
// attachment (the counters so far) on unit 2 and of the attachment that holds where a cut-short
// search goes on (resume_state) on unit 3; every other fragment discards, keeping its texels.
// The pixel pass keeps that grid index in the surface texel's x (its status in the texel), the
// mega-pixel pass keeps it + 1 in the third attachment's w (0: not cut short).
uniform int u_resume;
layout(binding = 2) uniform sampler2D u_resume_texels;
layout(binding = 3) uniform sampler2D u_resume_state;
// What the draw tells the host: rays still cut short, and (resumed) rays that got further.
layout(std430, binding = 0) buffer RayProgress {
    uint cut_short_rays;
    uint advanced_rays;
} u_progress;

layout(location = 0) out vec4 o_texel;
layout(location = 1) out vec4 o_surface;
layout(location = 2) out vec4 o_particles;

// How a ray's search ended (encode_pixel's status).
const int k_status_done = 0;      // a hit or a miss
const int k_status_cut_short = 1; // the loop ended early: llvmpipe ends every loop of a shader
                                  // invocation after 65535 iterations of all its loops together
                                  // (LP_MAX_TGSI_LOOP_ITERATIONS), which a model with
                                  // loops can reach

// Phases of trace_ray's evaluation loop.
const int k_phase_tile = 0;     // tile_bound's descent (intervals only)
const int k_phase_start = 1;    // Lipschitz: f at the entry point o + t0 v
const int k_phase_step = 2;     // Lipschitz: stepping towards t1 (march_lipschitz's loop)
const int k_phase_grid = 3;     // the grid: march_interval's descent, or march_dense
const int k_phase_bisect = 4;   // bisect_hit
const int k_phase_gradient = 5; // field_gradient's six samples
const int k_phase_done = 6;

// Upper bound of the evaluations of one ray or tile: a descent makes at most two interval
// evaluations per grid point and one point evaluation, the stepping at most k_max_steps; then
// the bisections and the gradient.
const int k_max_evaluations = 3 * 4097 + k_top_level + k_bisections + 6;

// 2 (gpu_passes/pass_uniforms.cpp): a loop count the compilers cannot see, for loops_intact().
uniform int u_loop_probe_count;

// Whether llvmpipe's loop limit (k_status_cut_short) is not yet reached. llvmpipe counts the
// iterations of every loop of an invocation against one limit; once it is reached, each loop
// ends after its first pass, so the model's own loops in the evaluation just made may have
// ended early and its value is not to be trusted. A loop of u_loop_probe_count passes then
// makes one.
bool loops_intact() {
    int passes = 0;
    for (int i = 0; i < u_loop_probe_count; ++i) {
        ++passes;
    }
    return passes == u_loop_probe_count;
}

// f at p; `failed` when the evaluation failed (hf_failed set, or NaN), which counts as outside.
float field(vec3 p, out bool failed) {
    float f = hf_model(p);
    failed = hf_failed || isnan(f);
    return f;
}

// What the tile pass proved for one tile (struct TileBound): no point of the bbox that a ray
// of the tile reaches at forward depth below `depth` is inside; `empty`: none at any depth.
struct TileBound {
    bool empty;
    float depth;
    int intervals;
};

// The tile texel of image point `point` (written by the tile pass).
TileBound tile_at(vec2 point) {
    ivec2 tiles = textureSize(u_tiles, 0);
    ivec2 tile = clamp(ivec2(floor(point / float(k_tile_size))) - u_origin / k_tile_size,
                       ivec2(0), tiles - 1);
    vec4 texel = texelFetch(u_tiles, tile, 0);
    return TileBound(texel.y != 0.0, texel.x, 0);
}

// Casts, clips, marches and shades the ray of image point `point` (pixel units, y down), or,
// with `tile_pass`, runs the descent of the tile whose top-left pixel corner is `point` into
// `tile` (the ray result is then unused).
//
// The C++ reference (trace_ray, march_*, bisect_hit, field_gradient, tile_bound) calls the
// field from many places. GLSL compilers inline every call, and a large model inlined nine
// times takes minutes to compile on llvmpipe (the tiger: 62 s, against 0.6 s for one call). So
// here the loops below make every evaluation of the ray or the tile through the single call of
// field() and the single call of hf_model_interval(), and a phase says what the value is for;
// the evaluations and their order are those of the reference.
// `status` says how the search ended (k_status_*). A ray of the interval or dense marching
// starts at grid index `resume_from` when that is not negative (else where its tile lets it, or
// at 0); when it is cut short, every grid point before `resume_at` is outside.
RaySample trace_ray(vec2 point, bool tile_pass, inout TileBound tile, int resume_from,
                    out int status, out int resume_at) {
    status = k_status_done;
    resume_at = 0;
    Ray ray = ray_at(point.x, point.y);
#ifdef HF_TAPE_TILES
    // The marching reads only the field's sign: the tile's tape has the whole one's there.
    hf_tape_use_tile(ivec2(floor(point)) - u_origin);
#endif
    RaySample result = RaySample(false, false, vec3(0.0), ray.direction, vec3(0.0, 0.0, 1.0),
                                 0.0, false, 0, 0, -1.0, 0);
    float t0 = 0.0;
    float t1 = 0.0;
    vec3 entry_normal = -ray.direction;
    // The grid the descent runs over: depths [u_depth_lo, u_depth_hi] for a tile, [t0, t1] for
    // a ray; K grid steps.
    int phase;
    int grid = 0;
    int k = 0;
    int level = k_top_level;
    vec2 tile_from = point;
    vec2 tile_to = min(point + float(k_tile_size), vec2(float(u_width), float(u_height)));
    if (tile_pass) {
        t0 = u_depth_lo;
        t1 = u_depth_hi;
        grid = max(grid_steps(t0, t1), 1);
        phase = k_phase_tile;
    } else {
        if (!clip_to_box(ray, u_box_min, u_box_max, t0, t1, entry_normal)) {
            return result;
        }
        grid = grid_steps(t0, t1);
        if (u_marching == k_marching_lipschitz) {
            phase = k_phase_start;
        } else {
            phase = k_phase_grid;
            if (resume_from >= 0) {
                k = resume_from;
            } else if (u_marching == k_marching_interval) {
                TileBound bound = tile_at(point);
                k = tile_start_index(ray, t0, t1, bound.depth, bound.empty);
            }
            // Dense: every grid point.
            level = (u_marching == k_marching_interval) ? segment_level(k) : 0;
            if (k > grid) {
                return result; // the tile is empty
            }
        }
    }

    // Lipschitz stepping: the last point outside (march_lipschitz's t and ft).
    float t = t0;
    float ft = 0.0;
    bool ft_ok = true;
    // The parameter of the next point evaluation on the ray: t0, a step's t', a grid point, a
    // bisection midpoint.
    float t_eval = (phase == k_phase_grid) ? grid_point(t0, t1, k) : t0;
    float lo = 0.0;
    float hi = 0.0;
    int bisections = 0;
    // Gradient samples taken, in the order +x, -x, +y, -y, +z, -z.
    int gradient_samples = 0;
    vec3 grad = vec3(0.0);
    bool grad_ok = true;

    // Rounds of the interval evaluations a lane wants (the tile descent, the grid descent above
    // the point level), then of its point evaluations (grid points, Lipschitz steps, bisection,
    // gradient). llvmpipe executes both sides of a branch its lanes take differently, so a
    // single loop doing either per iteration would pay for both evaluations every time.
    int evaluations_left = k_max_evaluations;
    bool limit_reached = false;
    for (int round = 0; round < k_max_evaluations && phase != k_phase_done && !limit_reached;
         ++round) {
        for (; evaluations_left > 0 &&
               (phase == k_phase_tile || (phase == k_phase_grid && level > k_point_level));
             --evaluations_left) {
            vec3 box_lo;
            vec3 box_hi;
            bool in_bbox = true;
            if (phase == k_phase_tile) {
                in_bbox = tile_box(tile_from, tile_to, grid_point(t0, t1, k),
                                   grid_point(t0, t1, k + (1 << level)), box_lo, box_hi);
            } else {
                int last = min(k + (1 << level) - 1, grid);
                segment_box(ray.origin + ray.direction * grid_point(t0, t1, k),
                            ray.origin + ray.direction * grid_point(t0, t1, last), box_lo,
                            box_hi);
            }
            vec2 bounds = vec2(-1.0);
            if (in_bbox) {
                bounds = hf_model_interval(box_lo, box_hi);
                ++result.intervals;
            }
            if (!loops_intact()) {
                limit_reached = true; // the search goes on from k in a resumed draw
                break;
            }
            if (bounds.y < 0.0) {
                k += 1 << level;
                level = segment_level(k);
                if (k >= grid + (tile_pass ? 0 : 1)) {
                    // Everything proved outside: an empty tile, or a miss.
                    tile.empty = tile_pass;
                    tile.depth = t1;
                    phase = k_phase_done;
                }
            } else if (phase == k_phase_tile) {
                if (level > u_tile_level && bounds.x < 0.0 && !is_unknown(bounds)) {
                    --level;
                } else {
                    tile.empty = false;
                    tile.depth = grid_point(t0, t1, k);
                    phase = k_phase_done;
                }
            } else if (bounds.x >= 0.0 || is_unknown(bounds)) {
                // Every point that does not fail is inside: test the first. Or nothing is
                // known: test the first point and climb again from there.
                level = 0;
            } else {
                --level;
            }
            if (phase == k_phase_grid && level <= k_point_level) {
                t_eval = grid_point(t0, t1, k);
            }
        }
        for (; evaluations_left > 0 && phase != k_phase_done &&
               !(phase == k_phase_tile || (phase == k_phase_grid && level > k_point_level));
             --evaluations_left) {
            vec3 q = ray.origin + ray.direction * t_eval;
            if (phase == k_phase_gradient) {
                vec3 offset = vec3(0.0);
                offset[gradient_samples / 2] =
                    (gradient_samples % 2 == 0) ? u_gradient_step : -u_gradient_step;
                q = result.p + offset;
            }
            bool failed;
#ifdef HF_TAPE_TILES
            if (phase == k_phase_gradient) {
                hf_tape_use_whole(); // normals need the field's value
            }
#endif
            float f = field(q, failed);
            ++result.evaluations;
            if (!loops_intact()) {
                limit_reached = true;
                break;
            }

            if (phase == k_phase_gradient) {
                grad_ok = grad_ok && !failed;
                grad[gradient_samples / 2] += (gradient_samples % 2 == 0) ? f : -f;
                ++gradient_samples;
                if (gradient_samples == 6) {
                    result.n = surface_normal(grad / (2.0 * u_gradient_step), grad_ok, result.v);
                    phase = k_phase_done;
                }
                continue;
            }

            ++result.steps;
            bool inside = !failed && f >= 0.0;
            if (phase == k_phase_grid) {
                if (inside) {
                    if (k == 0) {
                        result.hit = true;
                        result.cut = true;
                        result.t = t0;
                        result.p = ray.origin + ray.direction * t0;
                        result.n = entry_normal;
                        phase = k_phase_done;
                        continue;
                    }
                    lo = grid_point(t0, t1, k - 1);
                    hi = t_eval;
                    phase = k_phase_bisect;
                } else {
                    ++k;
                    if (k > grid) {
                        phase = k_phase_done; // a miss
                        continue;
                    }
                    if (u_marching == k_marching_interval) {
                        level = segment_level(k);
                    }
                    t_eval = grid_point(t0, t1, k);
                    continue;
                }
            } else if (phase == k_phase_start) {
                if (inside) {
                    result.hit = true;
                    result.cut = true;
                    result.t = t0;
                    result.p = ray.origin + ray.direction * t0;
                    result.n = entry_normal;
                    phase = k_phase_done;
                    continue;
                }
                ft = f;
                ft_ok = !failed;
                phase = k_phase_step;
            } else if (phase == k_phase_step) {
                if (inside) {
                    lo = t;
                    hi = t_eval;
                    phase = k_phase_bisect;
                } else {
                    t = t_eval;
                    ft = f;
                    ft_ok = !failed;
                }
            } else {
                if (inside) {
                    hi = t_eval;
                } else {
                    lo = t_eval;
                }
                ++bisections;
                if (bisections == k_bisections) {
                    result.hit = true;
                    result.t = hi;
                    result.p = ray.origin + ray.direction * hi;
                    phase = k_phase_gradient;
                    continue;
                }
            }

            if (phase == k_phase_step) {
                if (!(t < t1 && result.steps < k_max_steps)) {
                    phase = k_phase_done; // a miss
                    continue;
                }
                t_eval = min(t + lipschitz_step(ft, ft_ok), t1);
            } else {
                t_eval = 0.5 * (lo + hi);
            }
        }
    }
    if (phase != k_phase_done) {
        // Every grid point before k is outside (in the bisection or the gradient, k is the
        // first inside, which a resumed search finds again at once): the evaluation that met
        // the loop limit has not been used.
        status = k_status_cut_short;
    }
    // Where a search cut short goes on; after a hit of the grid, its first grid point inside
    // (what the mega-pixel pass resumes from when the particle search is cut short).
    resume_at = k;
    tile.intervals = result.intervals;
    if (result.hit) {
        result.silhouette = is_silhouette(result.n, result.v, u_threshold);
        result.e = light_intensity(result.n, result.p);
    }
    return result;
}

void main() {
    // Texel `cell` of the target is tile (tx, ty) of the image in the tile pass, block (bx, by)
    // in the mega-pixel pass, pixel (i, j) in the pixel pass. trace_ray is called once (each
    // call would inline the model again).
    ivec2 cell = ivec2(gl_FragCoord.xy);
    bool tile_pass = u_pass == k_pass_tiles;
    int cell_size = tile_pass ? k_tile_size : (u_pass == k_pass_megapixels) ? u_block : 1;
    ivec2 image_cell = cell + u_origin / cell_size;
    vec2 point = tile_pass ? vec2(image_cell * k_tile_size)
                 : (u_pass == k_pass_megapixels) ? megapixel_centre(u_block, image_cell.x, image_cell.y)
                                                 : vec2(image_cell) + 0.5;
    TileBound tile = TileBound(false, 0.0, 0);
    bool megapixel_pass = u_pass == k_pass_megapixels;
    // A resumed draw: the counters so far, and where the search goes on.
    vec4 earlier = vec4(0.0);
    int resume_from = -1;
    if (!tile_pass && u_resume != 0) {
        earlier = texelFetch(u_resume_texels, cell, 0);
        vec4 state = texelFetch(u_resume_state, cell, 0);
        if (megapixel_pass ? state.w == 0.0 : texel_status(earlier) != k_status_cut_short) {
            discard;
        }
        resume_from = megapixel_pass ? int(state.w) - 1 : int(state.x);
    }
    int status;
    int resume_at;
    RaySample result = trace_ray(point, tile_pass, tile, resume_from, status, resume_at);
    MegaPixel centre_block = no_megapixel();
    if (megapixel_pass) {
        if (status == k_status_cut_short) {
            // No centre yet: a resumed draw looks for it from resume_at (the Lipschitz stepping
            // is not resumed, its block has none).
            result.hit = false;
        }
        centre_block = megapixel_from_centre(result, u_right, u_up);
        if (centre_block.has_centre && u_stroke_anchor == k_anchor_surface &&
            u_style == k_style_strokes) {
            select_particles(result.p, result.n, result.v, image_cell.x, image_cell.y,
                             centre_block);
            if (!loops_intact() && u_marching != k_marching_lipschitz) {
                // The loop limit ended the particle search early, which would leave the block
                // particles that depend on its neighbours in the draw: a resumed draw finds
                // the hit again from its first grid point inside and searches afresh.
                status = k_status_cut_short;
                centre_block = no_megapixel();
            }
        }
    }
    o_surface = vec4(0.0, 0.0, 0.0, -1.0);
    o_particles = vec4(0.0);
    if (tile_pass) {
        o_texel = vec4(tile.depth, tile.empty ? 1.0 : 0.0, float(tile.intervals), 0.0);
        return;
    }
    if (status == k_status_cut_short) {
        atomicAdd(u_progress.cut_short_rays, 1u);
    }
    if (u_resume != 0 && (status != k_status_cut_short || resume_at > resume_from)) {
        atomicAdd(u_progress.advanced_rays, 1u);
    }
    if (megapixel_pass) {
        ivec2 counts = megapixel_counts(earlier);
        o_texel = encode_megapixel(centre_block, result.evaluations + counts.x,
                                   result.intervals + counts.y);
        o_surface = encode_particles_01(centre_block);
        o_particles = encode_particles_2(centre_block);
        if (status == k_status_cut_short) {
            o_particles.w = float(resume_at + 1);
        }
        return;
    }
    if (result.hit) {
        o_surface = vec4(result.n, result.t);
    }
    if (status == k_status_cut_short) {
        o_surface.x = float(resume_at);
    }
    if (u_lines == k_lines_contour) {
        result.silhouette = false;
    }
    MegaPixel block = no_megapixel();
    if (u_style == k_style_dither8 || u_style == k_style_dither4 || u_style == k_style_random) {
        block = decode_megapixel(texelFetch(u_megapixels, cell / u_block, 0));
    }
    o_texel = encode_pixel(pixel_grey(result, block, image_cell.x, image_cell.y),
                           pixel_class(result), status,
                           result.steps + int(earlier.y), result.evaluations + int(earlier.z),
                           result.intervals + int(earlier.w));
}
