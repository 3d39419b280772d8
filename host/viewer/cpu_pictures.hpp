#pragma once
// The viewer's pictures from the CPU reference (--backend cpu): each draw renders the picture
// with render_cpu on every core and uploads it into textures of the GPU renderer's formats.

#include <memory>
#include <optional>
#include <vector>

#include "host/cpu_reference/evaluation_choice.hpp"
#include "host/gl/float_texture.hpp"
#include "host/viewer/picture_source.hpp"

namespace hf::viewer {

class CpuPictures final : public PictureSource {
  public:
    /// Pictures of `model` (a successful compile, kept) in the current context of `gl`; the
    /// field is prepared for options.params and options.evaluation (prepare_cpu_field, which
    /// throws std::runtime_error for Tape without a tape).
    CpuPictures(const host::GlFunctions& gl, CompileResult model,
                const render::RenderOptions& options);

    bool draw(const render::RenderOptions& options, std::string& error) override;
    GLuint image_texture() const override { return image_ ? image_->id() : 0; }
    GLuint colour_texture() const override { return colour_ ? colour_->id() : 0; }
    bool picture_in_colour(render::Style style) const override;

  private:
    const host::GlFunctions* gl_;
    CompileResult model_;
    render::CpuField field_;
    /// The parameters field_ was prepared for.
    std::vector<double> field_params_;
    render::Evaluation field_evaluation_;
    std::optional<host::GlTexture> image_;
    std::optional<host::GlTexture> colour_;
};

} // namespace hf::viewer
