#pragma once
// Screenshots: exactly what the window shows, as an 8-bit grey PNG (RGB for a picture in colour).

#include <string>

#include "host/viewer/presenter.hpp"

namespace hf::viewer {

/// `pattern` with its first "%d" replaced by `frame` (a pattern without one is the path
/// itself).
std::string screenshot_path(const std::string& pattern, long long frame);

/// Captures what `presenter` shows of `source` in a `width` x `height` framebuffer and writes
/// it to `path` through a temporary file renamed over it. Returns false and sets `error` when
/// the capture or the write fails; nothing half-written is left then.
bool write_screenshot(const Presenter& presenter, const PresentSource& source, int width,
                      int height, const std::string& path, std::string& error);

} // namespace hf::viewer
