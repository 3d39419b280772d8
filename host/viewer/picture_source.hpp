#pragma once
// What the viewer draws its pictures with: the GPU renderer in the window's context, or the CPU
// reference, whose pictures are uploaded into textures of the GPU renderer's formats, so the
// presenter and the screenshots do not know which (README.md, "The viewer").

#include <memory>
#include <string>

#include "hf2glsl/compile.hpp"
#include "host/gl/gl_functions.hpp"
#include "host/render/render_options.hpp"

namespace hf::viewer {

/// Draws pictures of one model into textures.
class PictureSource {
  public:
    virtual ~PictureSource() = default;
    PictureSource(const PictureSource&) = delete;
    PictureSource& operator=(const PictureSource&) = delete;

    /// Draws the picture of `options`; false with `error` (a sentence) on failure.
    virtual bool draw(const render::RenderOptions& options, std::string& error) = 0;
    /// The last picture: an R32F texture of grey bytes 0..255, row 0 at the top.
    virtual GLuint image_texture() const = 0;
    /// The last picture in colour (where picture_in_colour): RGBA32F, channels 0..1.
    virtual GLuint colour_texture() const = 0;
    /// Whether pictures in `style` are in colour.
    virtual bool picture_in_colour(render::Style style) const = 0;

  protected:
    PictureSource() = default;
};

/// The GPU renderer of `model` in the current context of `gl` (GpuRenderer::create_for), or the
/// CPU reference with `backend` Cpu (options.evaluation Automatic, Tape or Tree); nullptr with
/// `error` where it cannot be made (a shader does not build, the model has no tape for Tape).
std::unique_ptr<PictureSource> make_picture_source(render::Backend backend,
                                                   const host::GlFunctions& gl,
                                                   const CompileResult& model,
                                                   const render::RenderOptions& options,
                                                   std::string& error);

} // namespace hf::viewer
