#version 450 core
// The viewer's H overlay (host/viewer/key_overlay.cpp): triangles in font pixels from the
// panel's top-left corner, y down, placed at u_origin (framebuffer pixels from its top-left
// corner) and magnified u_scale times. Drawn with an empty vertex array: gl_VertexID indexes
// the vertices.

struct OverlayVertex {
    vec2 position;
    float grey;
    float unused;
};

layout(std430, binding = 0) readonly buffer Vertices {
    OverlayVertex vertices[];
};

uniform vec2 u_origin;
uniform float u_scale;
// Size of the framebuffer drawn into, in pixels.
uniform vec2 u_target_size;

// The grey as a byte, flat: see overlay.frag.
flat out uint v_grey;

void main() {
    OverlayVertex vertex = vertices[gl_VertexID];
    vec2 pixel = u_origin + vertex.position * u_scale;
    gl_Position = vec4(pixel.x / u_target_size.x * 2.0 - 1.0,
                       1.0 - pixel.y / u_target_size.y * 2.0, 0.0, 1.0);
    v_grey = uint(round(vertex.grey * 255.0));
}
