#pragma once
// Shows the renderer's picture in a framebuffer (glsl/render/present.frag), and captures
// exactly what it shows for screenshots.

#include <optional>
#include <string>

#include "host/gl/gl_object.hpp"
#include "host/render/image.hpp"

namespace hf::viewer {

/// What one present draws: a picture texture and how it maps onto the framebuffer.
struct PresentSource {
    /// The renderer's image_texture(): R32F grey bytes 0..255, row 0 at the top; or with
    /// `colour` its colour_texture(): RGBA32F channels 0..1.
    GLuint texture = 0;
    /// Framebuffer pixels per picture pixel (1 full resolution, 2 half).
    int scale = 1;
    bool colour = false;
};

/// The blit program and its vertex array. Belongs to the context that was current at create().
class Presenter {
  public:
    /// Builds the program from render/fullscreen.vert and render/present.frag. Returns nullopt
    /// and sets `error` (with the driver's info log) when it does not build.
    static std::optional<Presenter> create(const host::GlFunctions& gl, std::string& error);

    /// Draws `source` into the default framebuffer of `width` x `height` pixels, the picture's
    /// top-left pixel at the window's top-left corner.
    void draw_to_window(const PresentSource& source, int width, int height) const;

    /// Draws `source` as draw_to_window() would into an offscreen `width` x `height` target and
    /// reads it back: the grey image the window shows, row 0 at the top. Returns nullopt and
    /// sets `error` when the target cannot be made or GL reports an error.
    std::optional<render::GreyImage> capture(const PresentSource& source, int width, int height,
                                             std::string& error) const;

    /// As capture(), in colour: the RGB image the window shows.
    std::optional<render::ColourImage> capture_colour(const PresentSource& source, int width,
                                                      int height, std::string& error) const;

  private:
    Presenter(const host::GlFunctions& gl, host::GlProgram program,
              host::GlVertexArray vertex_array)
        : gl_(&gl), program_(std::move(program)), vertex_array_(std::move(vertex_array)) {}

    /// Draws into the bound draw framebuffer, which is `height` pixels high.
    void draw(const PresentSource& source, int height) const;

    /// Draws `source` into an offscreen target of `channels` (1 grey, 4 RGBA) and reads it back,
    /// rows bottom-up as the window's; nullopt and `error` on failure.
    std::optional<std::vector<float>> draw_offscreen(const PresentSource& source, int width,
                                                     int height, int channels,
                                                     std::string& error) const;

    const host::GlFunctions* gl_;
    host::GlProgram program_;
    host::GlVertexArray vertex_array_;
};

} // namespace hf::viewer
