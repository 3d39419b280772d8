#version 450 core
// The viewer's blit: shows the renderer's picture (an R32F texture of grey bytes 0..255, or with
// u_colour an RGBA32F texture of channels 0..1; row 0 at the top) in the window's framebuffer, whose row 0 is at the bottom. Each picture pixel
// covers u_scale x u_scale framebuffer pixels from the top-left corner (2 while the camera
// moves and the picture is drawn at half resolution). Drawn with fullscreen.vert.

layout(binding = 0) uniform sampler2D u_image;
// Framebuffer pixels per picture pixel along each axis.
uniform int u_scale;
// Height of the framebuffer drawn into, in pixels.
uniform int u_target_height;
// Whether u_image is the colour picture.
uniform bool u_colour;

layout(location = 0) out vec4 o_colour;

void main() {
    ivec2 target = ivec2(gl_FragCoord.xy);
    ivec2 pixel = ivec2(target.x, u_target_height - 1 - target.y) / u_scale;
    pixel = clamp(pixel, ivec2(0), textureSize(u_image, 0) - 1);
    vec4 texel = texelFetch(u_image, pixel, 0);
    o_colour = u_colour ? vec4(texel.rgb, 1.0) : vec4(vec3(texel.x / 255.0), 1.0);
}
