#include "hf2glsl/atomic_write.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace hf {

std::optional<AtomicFile> AtomicFile::open(const std::string& path, std::string& error) {
    struct stat target {};
    if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) {
        if (S_ISDIR(target.st_mode)) {
            error = "cannot write '" + path + "': it is a folder";
            return std::nullopt;
        }
        // Renaming a temporary over a device or a pipe would replace it with a plain file.
        const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0) {
            error = "cannot write '" + path + "': " + std::strerror(errno);
            return std::nullopt;
        }
        return AtomicFile(path, std::string(), fd);
    }
    const std::size_t slash = path.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    std::string temporary =
        (slash == std::string::npos ? std::string() : folder) + "." + base + ".tmp-XXXXXX";
    const int fd = mkstemp(temporary.data());
    if (fd < 0) {
        error = "cannot write '" + path + "': " + std::strerror(errno);
        return std::nullopt;
    }
    return AtomicFile(path, std::move(temporary), fd);
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : path_(std::move(other.path_)), temporary_(std::move(other.temporary_)),
      fd_(std::exchange(other.fd_, -1)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
    if (this != &other) {
        discard();
        path_ = std::move(other.path_);
        temporary_ = std::move(other.temporary_);
        fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
        if (!temporary_.empty()) {
            std::remove(temporary_.c_str());
        }
    }
}

bool AtomicFile::fail(int code, std::string& error) {
    error = "cannot write '" + path_ + "': " + std::strerror(code);
    discard();
    return false;
}

bool AtomicFile::write(std::string_view bytes, std::string& error) {
    if (fd_ < 0) {
        error = "cannot write '" + path_ + "': the file is closed";
        return false;
    }
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            return fail(errno, error);
        }
        written += static_cast<std::size_t>(n);
    }
    return true;
}

bool AtomicFile::commit(std::string& error) {
    if (fd_ < 0) {
        error = "cannot write '" + path_ + "': the file is closed";
        return false;
    }
    if (temporary_.empty()) {
        const int fd = std::exchange(fd_, -1);
        if (::close(fd) != 0) {
            error = "cannot write '" + path_ + "': " + std::strerror(errno);
            return false;
        }
        return true;
    }
    if (::fsync(fd_) != 0 && errno != EINVAL) {
        return fail(errno, error);
    }
    // mkstemp creates 0600; give the file the usual permissions.
    ::fchmod(fd_, 0644);
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0 || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
        const int code = errno;
        std::remove(temporary_.c_str());
        error = "cannot write '" + path_ + "': " + std::strerror(code);
        return false;
    }
    return true;
}

bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error) {
    std::optional<AtomicFile> file = AtomicFile::open(path, error);
    return file && file->write(bytes, error) && file->commit(error);
}

} // namespace hf
