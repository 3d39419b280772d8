#pragma once
// 8-bit greyscale and RGB PNG encoding (libpng, png_rows.hpp) and decoding (stb_image).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/render/image.hpp"

namespace hf::render {

/// The PNG file bytes of `image` (8-bit grey, row 0 at the top). Empty when encoding fails or
/// the image is empty.
std::vector<std::uint8_t> encode_png(const GreyImage& image);

/// The PNG file bytes of `image` (8-bit RGB, row 0 at the top). Empty when encoding fails or
/// the image is empty.
std::vector<std::uint8_t> encode_png(const ColourImage& image);

/// Decodes PNG bytes to an 8-bit RGB image (a grey PNG's grey in all three channels). Returns
/// nullopt and sets `error` to a plain sentence when the bytes are not a PNG.
std::optional<ColourImage> decode_png_rgb(std::span<const std::uint8_t> bytes, std::string& error);

/// Reads a PNG file as an 8-bit RGB image; nullopt and `error` set on failure.
std::optional<ColourImage> read_png_rgb(const std::string& path, std::string& error);

/// Decodes PNG bytes to an 8-bit grey image (colour images are converted to grey by stb).
/// Returns nullopt and sets `error` to a plain sentence when the bytes are not a PNG.
std::optional<GreyImage> decode_png(std::span<const std::uint8_t> bytes, std::string& error);

/// Writes `image` as a PNG to `path` through a temporary file renamed over it (nothing
/// half-written survives a failure). Returns false and sets `error` on failure.
bool write_png(const std::string& path, const GreyImage& image, std::string& error);

/// Reads a PNG file as an 8-bit grey image; nullopt and `error` set on failure.
std::optional<GreyImage> read_png(const std::string& path, std::string& error);

} // namespace hf::render
