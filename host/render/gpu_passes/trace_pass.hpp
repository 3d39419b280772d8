#pragma once
// What the three passes of the trace program (trace.frag: tiles, mega-pixels, pixels) share.

namespace hf::render::gpu_passes {

// trace.frag's u_pass values.
inline constexpr int k_pass_megapixels = 0;
inline constexpr int k_pass_pixels = 1;
inline constexpr int k_pass_tiles = 2;

// The attachments a resumed draw of the pixel and of the mega-pixel pass reads where a search
// goes on from (trace.frag's u_resume_state): the surface texels, the second particle texels.
inline constexpr int k_pixel_state_attachment = 1;
inline constexpr int k_megapixel_state_attachment = 2;

// Every pass of the trace program has RGBA32F textures bound to both of its units, also
// those it does not read (targets not drawn to in that pass): llvmpipe compiles a shader
// variant for every combination of bound texture formats, and a large model takes seconds
// to compile, so the passes share one variant.

} // namespace hf::render::gpu_passes
