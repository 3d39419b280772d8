// `--style watercolour` (docs/rendering.md, "Watercolour"): the wash of a pixel from its light,
// surface colour, hit point in object space and the surface colours around it. C++ twin:
// host/render/watercolour.hpp / watercolour.cpp (same names, same arithmetic). Needs hash.glsl
// and camera.glsl; the colour pass binds the surface colour target (surface_colour.frag) and
// the pixel pass's surface target (n, t).

const vec3 k_paper_rgb = vec3(0.98, 0.965, 0.93);
const int k_wash_radius = 6;
const float k_wash_tolerance = 0.2;
const float k_wash_light_step = 0.2;
const float k_wet_edge = 1.0;
const float k_wet_edge_width = 1.5;
const float k_wobble_pixels = 2.5;
const float k_granulation_cell = 2.0;
const float k_wobble_cell = 10.0;
const float k_blotch_cell = 0.3;
const float k_paper_cell = 3.0;
const uint k_granulation_salt = 101u;
const uint k_blotch_salt = 102u;
const uint k_wobble_salt = 103u;
const uint k_paper_salt = 104u;

// The surface colour target (rgb, a = hit) and the pixel pass's surface target (n, t).
layout(binding = 1) uniform sampler2D u_surface_colour;
layout(binding = 2) uniform sampler2D u_surface;
// The image pixel of the targets' texel (0, 0).
uniform ivec2 u_origin;
// wash_unit: D / (sqrt(3) max(W, H) zoom).
uniform float u_wash_unit;
uniform uint u_seed;

float lattice_value(ivec3 c, uint seed) {
    return hash01(uint(c.x), hash(uint(c.y), uint(c.z), seed), seed);
}

float value_noise(vec3 q, uint seed) {
    vec3 f = floor(q);
    ivec3 c = ivec3(f);
    vec3 u = q - f;
    u = u * u * (3.0 - 2.0 * u);
    float planes[2];
    for (int z = 0; z < 2; ++z) {
        float bottom = mix(lattice_value(c + ivec3(0, 0, z), seed),
                           lattice_value(c + ivec3(1, 0, z), seed), u.x);
        float top = mix(lattice_value(c + ivec3(0, 1, z), seed),
                        lattice_value(c + ivec3(1, 1, z), seed), u.x);
        planes[z] = mix(bottom, top, u.y);
    }
    return mix(planes[0], planes[1], u.z);
}

float paper_texture(int i, int j, uint seed) {
    uint salted = seed + k_paper_salt;
    vec3 q = vec3((float(i) + 0.5) / k_paper_cell, (float(j) + 0.5) / k_paper_cell, 0.0);
    float grain = hash01(uint(i), uint(j), salted);
    return 0.6 * value_noise(q, salted) + 0.4 * grain;
}

vec3 paper_colour(float paper) {
    return k_paper_rgb * (0.97 + 0.03 * paper);
}

float wash_density(float light, float granulation, float blotch, float paper) {
    float base = 0.25 + 1.1 * pow(clamp(1.0 - light, 0.0, 1.0), 1.5);
    // Pigment settles in the paper's valleys, more of it in a deeper wash.
    float settling = 1.0 + 1.1 * (granulation - 0.5) * (0.3 + 0.7 * min(base, 1.0));
    return base * settling * (0.65 + 0.7 * blotch) * (0.85 + 0.3 * paper);
}

vec3 pigment_colour(vec3 colour, float density, vec3 paper) {
    vec3 absorbance = -log(max(0.9 * colour, vec3(0.02)));
    return paper * exp(-density * absorbance);
}

// A pixel of the neighbourhood a wash's boundary is looked for in: its surface colour target's
// texel (rgb, a = hit) and its light (grey / 255).
struct WashTexel {
    vec4 surface;
    float light;
};

// The WashTexel of target texel q; `image` is the composite's grey picture.
WashTexel wash_texel(sampler2D image, ivec2 q) {
    return WashTexel(texelFetch(u_surface_colour, q, 0),
                     clamp(texelFetch(image, q, 0).x, 0.0, 255.0) / 255.0);
}

// How a texel ends a wash (host/render/watercolour.hpp's WashEnding).
const int k_wash_goes_on = 0;
const int k_wash_edge = 1;
const int k_wash_step = 2;

int wash_ending(WashTexel texel, WashTexel centre) {
    if (texel.surface.a < 0.5) {
        return k_wash_edge;
    }
    vec3 change = abs(texel.surface.rgb - centre.surface.rgb);
    if (max(change.x, max(change.y, change.z)) > k_wash_tolerance) {
        return k_wash_edge;
    }
    return abs(texel.light - centre.light) > k_wash_light_step ? k_wash_step : k_wash_goes_on;
}

// The distances from target texel `texel` (a hit, WashTexel `centre`) to the nearest texel
// within k_wash_radius that ends its wash with an edge (x) and with a step (y);
// k_wash_radius + 1 where there is none. Texels outside the target (the image) end no wash.
vec2 wash_boundary_distances(sampler2D image, WashTexel centre, ivec2 texel) {
    ivec2 size = textureSize(u_surface_colour, 0);
    int none = (k_wash_radius + 1) * (k_wash_radius + 1);
    int edge = none;
    int light_step = none;
    for (int dy = -k_wash_radius; dy <= k_wash_radius; ++dy) {
        for (int dx = -k_wash_radius; dx <= k_wash_radius; ++dx) {
            int r2 = dx * dx + dy * dy;
            ivec2 q = texel + ivec2(dx, dy);
            if (r2 == 0 || r2 > k_wash_radius * k_wash_radius || (r2 >= edge && r2 >= light_step) ||
                q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) {
                continue;
            }
            int ending = wash_ending(wash_texel(image, q), centre);
            if (ending == k_wash_edge && r2 < edge) {
                edge = r2;
            } else if (ending == k_wash_step && r2 < light_step) {
                light_step = r2;
            }
        }
    }
    return vec2(sqrt(float(edge)), sqrt(float(light_step)));
}

vec3 watercolour_pixel(float light, vec3 colour, vec3 p, int i, int j, vec2 boundary) {
    float paper = paper_texture(i, j, u_seed);
    float wobble = k_wobble_pixels * value_noise(p / (k_wobble_cell * u_wash_unit),
                                                 u_seed + k_wobble_salt);
    float inside = boundary.x - wobble;
    if (inside <= 0.0) {
        return paper_colour(paper);
    }
    float granulation =
        value_noise(p / (k_granulation_cell * u_wash_unit), u_seed + k_granulation_salt);
    float blotch = value_noise(p / (k_blotch_cell * u_diagonal), u_seed + k_blotch_salt);
    float density = wash_density(light, granulation, blotch, paper) *
                    (1.0 + k_wet_edge * exp(-min(inside, boundary.y) / k_wet_edge_width));
    return pigment_colour(colour, density, paper_colour(paper));
}

// The watercolour RGB of target texel `texel`, `image` the composite's grey picture: paper
// where it shows no surface, else its wash.
vec3 watercolour_texel(sampler2D image, ivec2 texel) {
    ivec2 pixel = texel + u_origin;
    WashTexel centre = wash_texel(image, texel);
    if (centre.surface.a < 0.5) {
        return paper_colour(paper_texture(pixel.x, pixel.y, u_seed));
    }
    float t = texelFetch(u_surface, texel, 0).w;
    Ray ray = ray_at(float(pixel.x) + 0.5, float(pixel.y) + 0.5);
    vec3 p = ray.origin + ray.direction * max(t, 0.0);
    return watercolour_pixel(centre.light, centre.surface.rgb, p, pixel.x, pixel.y,
                             wash_boundary_distances(image, centre, texel));
}
