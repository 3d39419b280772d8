#include "host/render/png_io.hpp"

#include <fstream>
#include <iterator>
#include <string_view>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include "hf2glsl/atomic_write.hpp"

namespace hf::render {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

} // namespace

std::vector<std::uint8_t> encode_png(const GreyImage& image) {
    std::vector<std::uint8_t> out;
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() !=
            static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
        return out;
    }
    if (stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 1,
                               image.pixels.data(), image.width) == 0) {
        out.clear();
    }
    return out;
}

std::optional<GreyImage> decode_png(std::span<const std::uint8_t> bytes, std::string& error) {
    int width = 0;
    int height = 0;
    int channels = 0;
    stbi_uc* data = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width,
                                          &height, &channels, 1);
    if (data == nullptr) {
        error = std::string("not a readable PNG (") + stbi_failure_reason() + ")";
        return std::nullopt;
    }
    GreyImage image;
    image.width = width;
    image.height = height;
    image.pixels.assign(data,
                        data + static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    stbi_image_free(data);
    return image;
}

bool write_png(const std::string& path, const GreyImage& image, std::string& error) {
    std::vector<std::uint8_t> bytes = encode_png(image);
    if (bytes.empty()) {
        error = "cannot encode an empty image as PNG";
        return false;
    }
    return hf::write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), error);
}

std::optional<GreyImage> read_png(const std::string& path, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot open " + path;
        return std::nullopt;
    }
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    return decode_png(bytes, error);
}

} // namespace hf::render
