#pragma once
// 8-bit grey or RGB PNG written row by row (libpng), so a picture of any size is encoded without
// holding it whole.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace hf::render {

/// Takes the PNG's bytes in order; returns false and sets its error on failure.
using PngByteSink = std::function<bool(std::string_view bytes, std::string& error)>;

/// Encodes a width x height 8-bit PNG whose rows are given top to bottom: grey (1 channel) or
/// RGB (3 channels, R G B per pixel).
class PngRowWriter {
  public:
    /// Starts the PNG (its header goes to `sink`). Returns nullptr and sets `error` when the
    /// size is not positive, `channels` is not 1 or 3, or libpng fails.
    static std::unique_ptr<PngRowWriter> start(int width, int height, PngByteSink sink,
                                               std::string& error, int channels = 1);

    PngRowWriter(const PngRowWriter&) = delete;
    PngRowWriter& operator=(const PngRowWriter&) = delete;
    ~PngRowWriter();

    /// Encodes the next rows: `pixels` holds whole rows of `width` times `channels` bytes. Returns
    /// false and sets `error` when they are more rows than the image has, the sink fails or libpng
    /// does.
    bool write_rows(std::span<const std::uint8_t> pixels, std::string& error);

    /// Ends the PNG after its last row. Returns false and sets `error` when rows are missing or
    /// writing fails.
    bool finish(std::string& error);

    int width() const { return width_; }
    int channels() const { return channels_; }
    int height() const { return height_; }
    /// Rows written so far.
    int rows_written() const { return rows_written_; }

  private:
    PngRowWriter(int width, int height, int channels, PngByteSink sink);

    /// libpng's callbacks (png_rows.cpp).
    friend struct PngCallbacks;

    int width_;
    int height_;
    int channels_;
    int rows_written_ = 0;
    PngByteSink sink_;
    /// libpng's write and info structs (png_structp, png_infop).
    void* png_ = nullptr;
    void* info_ = nullptr;
    /// What failed, set before libpng's error path long-jumps back.
    std::string error_;
};

} // namespace hf::render
