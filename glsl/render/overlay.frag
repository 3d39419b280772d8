#version 450 core
// The viewer's H overlay: each triangle in its own grey (drawn with overlay.vert). The grey comes
// as a flat byte, not an interpolated float: Mesa 22.3's llvmpipe takes a shader that writes an
// interpolated colour through its linear rasterizer, which filled one 64x64 tile of the panel
// in red alone (LP_PERF=no_rast_linear made it right).

flat in uint v_grey;

layout(location = 0) out vec4 o_colour;

void main() { o_colour = vec4(vec3(float(v_grey) / 255.0), 1.0); }
