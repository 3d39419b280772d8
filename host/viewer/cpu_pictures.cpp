#include "host/viewer/cpu_pictures.hpp"

#include <utility>

#include "host/cpu_reference/cpu_renderer.hpp"
#include "host/render/colour.hpp"

namespace hf::viewer {

CpuPictures::CpuPictures(const host::GlFunctions& gl, CompileResult model,
                         const render::RenderOptions& options)
    : gl_(&gl), model_(std::move(model)), field_(render::prepare_cpu_field(model_, options)),
      field_params_(options.params), field_evaluation_(options.evaluation) {}

bool CpuPictures::picture_in_colour(render::Style style) const {
    return render::model_has_colour(model_) || render::is_colour_style(style);
}

bool CpuPictures::draw(const render::RenderOptions& options, std::string& error) {
    render::RenderResult picture;
    try {
        if (options.params != field_params_ || options.evaluation != field_evaluation_) {
            field_ = render::prepare_cpu_field(model_, options);
            field_params_ = options.params;
            field_evaluation_ = options.evaluation;
        }
        picture = render::render_cpu(model_, field_, options, render::whole_image(options));
    } catch (const std::exception& failed) {
        error = failed.what();
        return false;
    }
    // Rows top first, as the GPU renderer's targets hold them.
    const std::vector<float> grey(picture.image.pixels.begin(), picture.image.pixels.end());
    image_ = host::create_float_texture(*gl_, options.width, options.height, 1, grey, error);
    if (!image_) {
        return false;
    }
    if (!picture_in_colour(options.style)) {
        colour_.reset();
        return true;
    }
    std::vector<float> rgba;
    rgba.reserve(picture.colour.size() / 3 * 4);
    for (std::size_t k = 0; k + 2 < picture.colour.size(); k += 3) {
        for (std::size_t c = 0; c < 3; ++c) {
            rgba.push_back(static_cast<float>(picture.colour[k + c]) / 255.0f);
        }
        rgba.push_back(1.0f);
    }
    colour_ = host::create_float_texture(*gl_, options.width, options.height, 4, rgba, error);
    return colour_.has_value();
}

} // namespace hf::viewer
