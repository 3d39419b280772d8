#pragma once
// The H overlay: the list of keys drawn over the picture in the top-left corner
// (glsl/render/overlay.vert and overlay.frag), at twice the font's size where it fits.

#include <optional>
#include <string>

#include "host/gl/gl_object.hpp"

namespace hf::viewer {

/// The overlay's program and its triangles (key_overlay_geometry()). Belongs to the context
/// that was current at create().
class KeyOverlay {
  public:
    /// Builds the program and uploads the list of keys. Returns nullopt and sets `error` (with
    /// the driver's info log) when it does not build.
    static std::optional<KeyOverlay> create(const host::GlFunctions& gl, std::string& error);

    /// Draws the list over the bound draw framebuffer of `width` x `height` pixels, its
    /// top-left corner `k_overlay_inset` pixels from the framebuffer's: at scale 2 when the
    /// panel fits, else 1.
    void draw(int width, int height) const;

    /// The scale draw() uses in a framebuffer of `width` x `height`.
    int scale_for(int width, int height) const;

  private:
    KeyOverlay(const host::GlFunctions& gl, host::GlProgram program,
               host::GlVertexArray vertex_array, host::GlBuffer vertices, int vertex_count,
               float panel_width, float panel_height)
        : gl_(&gl), program_(std::move(program)), vertex_array_(std::move(vertex_array)),
          vertices_(std::move(vertices)), vertex_count_(vertex_count), panel_width_(panel_width),
          panel_height_(panel_height) {}

    const host::GlFunctions* gl_;
    host::GlProgram program_;
    host::GlVertexArray vertex_array_;
    host::GlBuffer vertices_;
    int vertex_count_;
    float panel_width_;
    float panel_height_;
};

/// Framebuffer pixels between the window's top-left corner and the overlay's.
inline constexpr int k_overlay_inset = 8;

} // namespace hf::viewer
