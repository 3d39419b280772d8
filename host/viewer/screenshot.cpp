#include "host/viewer/screenshot.hpp"

#include <optional>
#include <string_view>

#include "hf2glsl/atomic_write.hpp"
#include "host/render/png_io.hpp"

namespace hf::viewer {

std::string screenshot_path(const std::string& pattern, long long frame) {
    const std::size_t at = pattern.find("%d");
    if (at == std::string::npos) {
        return pattern;
    }
    return pattern.substr(0, at) + std::to_string(frame) + pattern.substr(at + 2);
}

bool write_screenshot(const Presenter& presenter, const PresentSource& source, int width,
                      int height, const std::string& path, std::string& error) {
    bool captured = false;
    std::vector<std::uint8_t> png;
    if (source.colour) {
        const std::optional<render::ColourImage> image =
            presenter.capture_colour(source, width, height, error);
        captured = image.has_value();
        png = image ? render::encode_png(*image) : png;
    } else {
        const std::optional<render::GreyImage> image =
            presenter.capture(source, width, height, error);
        captured = image.has_value();
        png = image ? render::encode_png(*image) : png;
    }
    if (!captured) {
        error = "cannot capture the window: " + error;
        return false;
    }
    if (png.empty()) {
        error = "cannot encode the screenshot as PNG";
        return false;
    }
    return write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), error);
}

} // namespace hf::viewer
