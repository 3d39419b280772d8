#include "host/render/png_rows.hpp"

#include <csetjmp>
#include <utility>

#include <png.h>

namespace hf::render {

// libpng reports failures by long-jumping to the setjmp of the call that is in progress, so
// every call into it below sits in a function whose frames between the setjmp and libpng hold
// nothing with a destructor.
struct PngCallbacks {
    static void write(png_structp png, png_bytep data, std::size_t length) {
        auto* writer = static_cast<PngRowWriter*>(png_get_io_ptr(png));
        if (!writer->sink_(std::string_view(reinterpret_cast<const char*>(data), length),
                           writer->error_)) {
            png_error(png, "the PNG's bytes could not be written");
        }
    }

    static void flush(png_structp) {}

    static void error(png_structp png, png_const_charp message) {
        auto* writer = static_cast<PngRowWriter*>(png_get_error_ptr(png));
        if (writer->error_.empty()) {
            writer->error_ = std::string("libpng: ") + message;
        }
        png_longjmp(png, 1);
    }

    static void warning(png_structp, png_const_charp) {}
};

namespace {

/// Writes the header (IHDR) of an 8-bit grey (1 channel) or RGB PNG; false when libpng failed.
bool write_header(png_structp png, png_infop info, int width, int height, int channels) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    return true;
}

/// Encodes `count` rows of `row_bytes` bytes from `pixels`; false when libpng failed.
bool write_png_rows(png_structp png, const std::uint8_t* pixels, std::size_t row_bytes, int count) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    for (int row = 0; row < count; ++row) {
        // libpng does not write through the row pointer; its type is not const.
        png_write_row(png,
                      const_cast<png_bytep>(pixels + static_cast<std::size_t>(row) * row_bytes));
    }
    return true;
}

/// Writes the end of the PNG (IEND); false when libpng failed.
bool write_end(png_structp png, png_infop info) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    png_write_end(png, info);
    return true;
}

} // namespace

PngRowWriter::PngRowWriter(int width, int height, int channels, PngByteSink sink)
    : width_(width), height_(height), channels_(channels), sink_(std::move(sink)) {}

PngRowWriter::~PngRowWriter() {
    auto* png = static_cast<png_structp>(png_);
    auto* info = static_cast<png_infop>(info_);
    png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
}

std::unique_ptr<PngRowWriter> PngRowWriter::start(int width, int height, PngByteSink sink,
                                                  std::string& error, int channels) {
    if (width < 1 || height < 1) {
        error = "cannot encode an empty image as PNG";
        return nullptr;
    }
    if (channels != 1 && channels != 3) {
        error = "a PNG row writer writes grey (1 channel) or RGB (3), not " +
                std::to_string(channels) + " channels";
        return nullptr;
    }
    std::unique_ptr<PngRowWriter> writer(
        new PngRowWriter(width, height, channels, std::move(sink)));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, writer.get(),
                                              PngCallbacks::error, PngCallbacks::warning);
    if (png == nullptr) {
        error = "libpng: cannot start a PNG";
        return nullptr;
    }
    writer->png_ = png;
    png_infop info = png_create_info_struct(png);
    if (info == nullptr) {
        error = "libpng: cannot start a PNG";
        return nullptr;
    }
    writer->info_ = info;
    png_set_write_fn(png, writer.get(), PngCallbacks::write, PngCallbacks::flush);
    if (!write_header(png, info, width, height, channels)) {
        error = writer->error_;
        return nullptr;
    }
    return writer;
}

bool PngRowWriter::write_rows(std::span<const std::uint8_t> pixels, std::string& error) {
    const std::size_t row_bytes = static_cast<std::size_t>(width_) * channels_;
    if (pixels.size() % row_bytes != 0) {
        error = "a PNG row is " + std::to_string(row_bytes) + " bytes, not part of one";
        return false;
    }
    const auto count = static_cast<int>(pixels.size() / row_bytes);
    if (count > height_ - rows_written_) {
        error = "the PNG has only " + std::to_string(height_) + " rows";
        return false;
    }
    if (!write_png_rows(static_cast<png_structp>(png_), pixels.data(), row_bytes, count)) {
        error = error_;
        return false;
    }
    rows_written_ += count;
    return true;
}

bool PngRowWriter::finish(std::string& error) {
    if (rows_written_ != height_) {
        error = "the PNG got " + std::to_string(rows_written_) + " of its " +
                std::to_string(height_) + " rows";
        return false;
    }
    if (!write_end(static_cast<png_structp>(png_), static_cast<png_infop>(info_))) {
        error = error_;
        return false;
    }
    return true;
}

} // namespace hf::render
