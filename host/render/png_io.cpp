#include "host/render/png_io.hpp"

#include <fstream>
#include <iterator>
#include <memory>
#include <string_view>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include "hf2glsl/atomic_write.hpp"
#include "host/render/png_rows.hpp"

namespace hf::render {

namespace {

/// Encodes `image` into `sink`; false with `error` when it is empty or the sink fails.
bool encode_into(const GreyImage& image, PngByteSink sink, std::string& error) {
    if (image.pixels.size() != image.pixel_count()) {
        error = "cannot encode an image whose pixels do not fill it";
        return false;
    }
    std::unique_ptr<PngRowWriter> writer =
        PngRowWriter::start(image.width, image.height, std::move(sink), error);
    return writer && writer->write_rows(image.pixels, error) && writer->finish(error);
}

} // namespace

std::vector<std::uint8_t> encode_png(const GreyImage& image) {
    std::vector<std::uint8_t> out;
    std::string error;
    const bool encoded = encode_into(
        image,
        [&out](std::string_view bytes, std::string&) {
            out.insert(out.end(), bytes.begin(), bytes.end());
            return true;
        },
        error);
    if (!encoded) {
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
    if (image.width <= 0 || image.height <= 0) {
        error = "cannot encode an empty image as PNG";
        return false;
    }
    std::optional<hf::AtomicFile> file = hf::AtomicFile::open(path, error);
    return file &&
           encode_into(
               image,
               [&file](std::string_view bytes, std::string& sink_error) {
                   return file->write(bytes, sink_error);
               },
               error) &&
           file->commit(error);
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
