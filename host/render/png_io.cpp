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

/// Encodes the `channels` x W x H bytes `pixels` into `sink`; false with `error` when they do
/// not fill the image or the sink fails.
bool encode_into(int width, int height, int channels, std::span<const std::uint8_t> pixels,
                 PngByteSink sink, std::string& error) {
    if (width <= 0 || height <= 0 ||
        pixels.size() != static_cast<std::size_t>(channels) * static_cast<std::size_t>(width) *
                             static_cast<std::size_t>(height)) {
        error = "cannot encode an image whose pixels do not fill it";
        return false;
    }
    std::unique_ptr<PngRowWriter> writer =
        PngRowWriter::start(width, height, std::move(sink), error, channels);
    return writer && writer->write_rows(pixels, error) && writer->finish(error);
}

bool encode_into(const GreyImage& image, PngByteSink sink, std::string& error) {
    return encode_into(image.width, image.height, 1, image.pixels, std::move(sink), error);
}

/// The PNG bytes of the `channels` x W x H bytes `pixels`; empty when encoding fails.
std::vector<std::uint8_t> encode_bytes(int width, int height, int channels,
                                       std::span<const std::uint8_t> pixels) {
    std::vector<std::uint8_t> out;
    std::string error;
    const bool encoded = encode_into(
        width, height, channels, pixels,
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

/// The bytes of the file at `path`; nullopt and `error` when it cannot be opened.
std::optional<std::vector<std::uint8_t>> file_bytes(const std::string& path, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot open " + path;
        return std::nullopt;
    }
    return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
}

/// stb's decode of `bytes` into `channels` per pixel; nullptr and `error` when not a PNG.
stbi_uc* decode_with_stb(std::span<const std::uint8_t> bytes, int channels, int& width, int& height,
                         std::string& error) {
    int file_channels = 0;
    stbi_uc* data = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width,
                                          &height, &file_channels, channels);
    if (data == nullptr) {
        error = std::string("not a readable PNG (") + stbi_failure_reason() + ")";
    }
    return data;
}

} // namespace

std::vector<std::uint8_t> encode_png(const GreyImage& image) {
    return encode_bytes(image.width, image.height, 1, image.pixels);
}

std::vector<std::uint8_t> encode_png(const ColourImage& image) {
    return encode_bytes(image.width, image.height, 3, image.rgb);
}

std::optional<ColourImage> decode_png_rgb(std::span<const std::uint8_t> bytes, std::string& error) {
    ColourImage image;
    stbi_uc* data = decode_with_stb(bytes, 3, image.width, image.height, error);
    if (data == nullptr) {
        return std::nullopt;
    }
    image.rgb.assign(data, data + 3 * image.pixel_count());
    stbi_image_free(data);
    return image;
}

std::optional<ColourImage> read_png_rgb(const std::string& path, std::string& error) {
    const std::optional<std::vector<std::uint8_t>> bytes = file_bytes(path, error);
    return bytes ? decode_png_rgb(*bytes, error) : std::nullopt;
}

std::optional<GreyImage> decode_png(std::span<const std::uint8_t> bytes, std::string& error) {
    int width = 0;
    int height = 0;
    stbi_uc* data = decode_with_stb(bytes, 1, width, height, error);
    if (data == nullptr) {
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
    const std::optional<std::vector<std::uint8_t>> bytes = file_bytes(path, error);
    return bytes ? decode_png(*bytes, error) : std::nullopt;
}

} // namespace hf::render
