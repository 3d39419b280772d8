// Passes (a) and (b) of the GPU renderer (host/render/gpu_renderer.cpp): one ray per fragment.
// Compiled after "#version 450", the model's GLSL (float hf_model(vec3 p), bool hf_failed) and
// hash, bayer, camera, lighting, stroke_rules, marching, shading, megapixels, styles and
// particles.glsl.
//
// u_pass 0, the mega-pixel pass: fragment (bx, by) of a ceil(W/n) x ceil(H/n) target traces
// block (bx, by)'s centre ray and writes its texel to output 0 and its particles to outputs 1 and 2
// (megapixels.glsl).
// u_pass 1, the pixel pass: fragment (i, j) of a W x H target traces pixel (i, j)'s ray and
// writes (grey byte, class, steps, field evaluations) to output 0 and the surface texel
// (unit outward normal, ray parameter t of the hit; t = -1 for a miss) to output 1, which the
// line pass reads (edges.glsl); styles that dither read the block's texel from the mega-pixel
// target. The mega-pixel target has a second attachment as well, so that both passes draw into
// the same formats and llvmpipe compiles one shader variant.
// Targets are stored top row first: fragment row j is image row j (y down), so no flip is
// needed anywhere and the read-back is already in PNG order.

const int k_pass_megapixels = 0;
const int k_pass_pixels = 1;

uniform int u_pass;
// Mega-pixel width n of the style (8; 4 for dither4).
uniform int u_block;

layout(binding = 0) uniform sampler2D u_megapixels;

layout(location = 0) out vec4 o_texel;
layout(location = 1) out vec4 o_surface;
layout(location = 2) out vec4 o_particles;

// Phases of trace_ray's evaluation loop.
const int k_phase_start = 0;    // f at the entry point o + t0 v
const int k_phase_step = 1;     // stepping towards t1 (march_ray's loop)
const int k_phase_bisect = 2;   // bisect_hit
const int k_phase_gradient = 3; // field_gradient's six samples
const int k_phase_done = 4;

// Upper bound of the evaluations of one ray: the stepping loop, the bisections, the gradient.
const int k_max_evaluations = k_max_steps + k_bisections + 6;

// f at p; `failed` when the evaluation failed (hf_failed set, or NaN), which counts as outside.
float field(vec3 p, out bool failed) {
    float f = hf_model(p);
    failed = hf_failed || isnan(f);
    return f;
}

// Casts, clips, marches and shades the ray of image point `point` (pixel units, y down).
//
// The C++ reference (trace_ray, march_ray, bisect_hit, field_gradient) calls the field from
// nine places. GLSL compilers inline every call, and a large model inlined nine times takes
// minutes to compile on llvmpipe (the tiger: 62 s, against 0.6 s for one call). So here one
// loop makes every evaluation of the ray through the single call of field() below, and a phase
// says what the value is for; the evaluations and their order are those of the reference.
RaySample trace_ray(vec2 point) {
    Ray ray = ray_at(point.x, point.y);
    RaySample result =
        RaySample(false, false, vec3(0.0), ray.direction, vec3(0.0, 0.0, 1.0), 0.0, false, 0, 0);
    float t0;
    float t1;
    vec3 entry_normal;
    if (!clip_to_box(ray, u_box_min, u_box_max, t0, t1, entry_normal)) {
        return result;
    }

    int phase = k_phase_start;
    // Stepping: the last point outside (march_ray's t and ft), the slope estimate g.
    float t = t0;
    float ft = 0.0;
    bool ft_ok = true;
    float g = 0.0;
    // The parameter of the next evaluation on the ray: t0, a step's t', a bisection midpoint.
    float t_eval = t0;
    float lo = 0.0;
    float hi = 0.0;
    int bisections = 0;
    // Gradient samples taken, in the order +x, -x, +y, -y, +z, -z.
    int gradient_samples = 0;
    vec3 grad = vec3(0.0);
    bool grad_ok = true;

    for (int i = 0; i < k_max_evaluations && phase != k_phase_done; ++i) {
        vec3 q = ray.origin + ray.direction * t_eval;
        if (phase == k_phase_gradient) {
            vec3 offset = vec3(0.0);
            offset[gradient_samples / 2] =
                (gradient_samples % 2 == 0) ? u_gradient_step : -u_gradient_step;
            q = result.p + offset;
        }
        bool failed;
        float f = field(q, failed);
        ++result.evaluations;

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
        if (phase == k_phase_start) {
            if (inside) {
                result.hit = true;
                result.cut = true;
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
                if (!failed && ft_ok) {
                    g = max(g, abs(f - ft) / (t_eval - t));
                }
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
            float h = (u_marching == k_marching_lipschitz) ? lipschitz_step(ft, ft_ok)
                                                            : adaptive_step(ft, ft_ok, g);
            t_eval = min(t + h, t1);
        } else {
            t_eval = 0.5 * (lo + hi);
        }
    }
    if (result.hit) {
        result.silhouette = is_silhouette(result.n, result.v, u_threshold);
        result.e = light_intensity(result.n, result.p);
    }
    return result;
}

void main() {
    // Block (bx, by) in the mega-pixel pass, pixel (i, j) in the pixel pass.
    ivec2 cell = ivec2(gl_FragCoord.xy);
    vec2 point = (u_pass == k_pass_megapixels) ? megapixel_centre(u_block, cell.x, cell.y)
                                               : vec2(cell) + 0.5;
    RaySample result = trace_ray(point);
    o_surface = vec4(0.0, 0.0, 0.0, -1.0);
    o_particles = vec4(0.0);
    if (u_pass == k_pass_megapixels) {
        MegaPixel centre_block = megapixel_from_centre(result, u_right, u_up);
        if (centre_block.has_centre && u_stroke_anchor == k_anchor_surface &&
            u_style == k_style_strokes) {
            select_particles(result.p, result.n, result.v, cell.x, cell.y, centre_block);
        }
        o_texel = encode_megapixel(centre_block, result.evaluations);
        o_surface = encode_particles_01(centre_block);
        o_particles = encode_particles_2(centre_block);
        return;
    }
    if (result.hit) {
        Ray ray = ray_at(point.x, point.y);
        o_surface = vec4(result.n, dot(result.p - ray.origin, ray.direction));
    }
    if (u_lines == k_lines_contour) {
        result.silhouette = false;
    }
    MegaPixel block = no_megapixel();
    if (u_style == k_style_dither8 || u_style == k_style_dither4 || u_style == k_style_random) {
        block = decode_megapixel(texelFetch(u_megapixels, cell / u_block, 0));
    }
    o_texel = vec4(float(pixel_grey(result, block, cell.x, cell.y)), float(pixel_class(result)),
                   float(result.steps), float(result.evaluations));
}
