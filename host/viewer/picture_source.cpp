#include "host/viewer/picture_source.hpp"

#include <stdexcept>
#include <utility>

#include "host/render/gpu_renderer.hpp"
#include "host/viewer/cpu_pictures.hpp"

namespace hf::viewer {

namespace {

/// The GPU renderer's pictures.
class GpuPictures final : public PictureSource {
  public:
    explicit GpuPictures(render::GpuRenderer renderer) : renderer_(std::move(renderer)) {}

    bool draw(const render::RenderOptions& options, std::string& error) override {
        return renderer_.draw(options, error);
    }
    GLuint image_texture() const override { return renderer_.image_texture(); }
    GLuint colour_texture() const override { return renderer_.colour_texture(); }
    bool picture_in_colour(render::Style style) const override {
        return renderer_.picture_in_colour(style);
    }

  private:
    render::GpuRenderer renderer_;
};

} // namespace

std::unique_ptr<PictureSource> make_picture_source(render::Backend backend,
                                                   const host::GlFunctions& gl,
                                                   const CompileResult& model,
                                                   const render::RenderOptions& options,
                                                   std::string& error) {
    if (backend == render::Backend::Cpu) {
        try {
            return std::make_unique<CpuPictures>(gl, model, options);
        } catch (const std::exception& refused) {
            error = refused.what();
            return nullptr;
        }
    }
    std::optional<render::GpuRenderer> renderer =
        render::GpuRenderer::create_for(gl, model, options, error);
    if (!renderer) {
        return nullptr;
    }
    return std::make_unique<GpuPictures>(std::move(*renderer));
}

} // namespace hf::viewer
