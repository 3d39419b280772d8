#pragma once
// What the texels of the GPU renderer's targets hold (glsl/render/): their channels and how the
// host decodes them, for the targets, the passes and the read-back.

namespace hf::render::gpu_passes {

// Channels of the pixel target's texels (styles.glsl's encode_pixel): grey + 256 class, steps,
// field evaluations, interval evaluations.
inline constexpr int k_pixel_channels = 4;
// styles.glsl's k_class_background and k_class_silhouette.
inline constexpr int k_class_background = 0;
inline constexpr int k_class_silhouette = 1;
// trace.frag's k_status_*: how a pixel's search ended.
inline constexpr int k_status_cut_short = 1;

/// The status of a pixel texel (styles.glsl's encode_pixel).
inline int texel_status(const float* texel) { return static_cast<int>(texel[0]) / 1024; }

/// The class of a pixel texel (styles.glsl's texel_class).
inline int texel_class(const float* texel) { return (static_cast<int>(texel[0]) / 256) % 4; }

/// Whether a pixel texel is not background.
inline bool texel_hit(const float* texel) { return texel_class(texel) != k_class_background; }

// Channels of the mega-pixel target's texels (megapixels.glsl): E, direction, counts (field
// evaluations + k_megapixel_interval_unit * interval evaluations).
inline constexpr int k_megapixel_channels = 4;
inline constexpr float k_megapixel_interval_unit = 16384.0f;
// Channels of the tile target's texels (trace.frag): depth, empty, interval evaluations, 0.
inline constexpr int k_tile_channels = 4;
// Field evaluations of the gradient, made by every ray with a hit that is not a cut.
inline constexpr int k_gradient_evaluations = 6;
// Channels of the colour target's texels (colour.frag): R, G, B, 1; and of the surface colour
// target's (surface_colour.frag): R, G, B, hit.
inline constexpr int k_colour_channels = 4;
// Side in pixels of the line pass's flag tiles (lines.frag).
inline constexpr int k_flag_tile_size = 8;

} // namespace hf::render::gpu_passes
