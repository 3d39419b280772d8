#pragma once
// Writing output files so that a failure never leaves a broken or truncated file behind.

#include <string>
#include <string_view>

namespace hf {

/// Writes `bytes` to `path` through a temporary file in the same folder, flushed and then
/// renamed over `path`. On failure returns false, sets `error` to a plain sentence, removes the
/// temporary and leaves any existing `path` as it was. An existing `path` that is not a regular
/// file (a device such as /dev/stdout or /dev/full, a pipe) is written directly instead, so it
/// is never replaced by a plain file; a folder is refused.
bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error);

} // namespace hf
