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
    const std::optional<render::GreyImage> image = presenter.capture(source, width, height, error);
    if (!image) {
        error = "cannot capture the window: " + error;
        return false;
    }
    const std::vector<std::uint8_t> png = render::encode_png(*image);
    if (png.empty()) {
        error = "cannot encode the screenshot as PNG";
        return false;
    }
    return write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), error);
}

} // namespace hf::viewer
