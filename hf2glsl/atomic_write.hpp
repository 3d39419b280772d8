#pragma once
// Writing output files so that a failure never leaves a broken or truncated file behind.

#include <optional>
#include <string>
#include <string_view>

namespace hf {

/// An output file written piece by piece that appears at its path only when committed: the
/// pieces go to a temporary file in the same folder, flushed and renamed over the path by
/// commit(); a file destroyed before (a failure, an exception) removes its temporary and leaves
/// any existing file at the path as it was. An existing path that is not a regular file (a
/// device such as /dev/stdout or /dev/full, a pipe) is written directly instead, so it is never
/// replaced by a plain file; a folder is refused.
class AtomicFile {
  public:
    /// Opens the temporary for `path` (or `path` itself, see above). Returns nullopt and sets
    /// `error` to a plain sentence when it cannot.
    static std::optional<AtomicFile> open(const std::string& path, std::string& error);

    AtomicFile(AtomicFile&& other) noexcept;
    AtomicFile& operator=(AtomicFile&& other) noexcept;
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();

    /// Appends `bytes`. Returns false and sets `error` on failure (the file is then useless).
    bool write(std::string_view bytes, std::string& error);

    /// Flushes and renames the temporary over the path. Returns false, sets `error` and removes
    /// the temporary on failure.
    bool commit(std::string& error);

  private:
    AtomicFile(std::string path, std::string temporary, int fd)
        : path_(std::move(path)), temporary_(std::move(temporary)), fd_(fd) {}

    /// Closes the descriptor and removes the temporary, if any.
    void discard();
    /// Sets `error` to the sentence for errno `code`.
    bool fail(int code, std::string& error);

    std::string path_;
    /// Empty when writing straight into a file that is not a regular one.
    std::string temporary_;
    int fd_ = -1;
};

/// Writes `bytes` to `path` as one AtomicFile. On failure returns false, sets `error` to a plain
/// sentence and leaves any existing `path` as it was.
bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error);

} // namespace hf
