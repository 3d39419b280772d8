#include "hf2glsl/atomic_write.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hf {

namespace {

/// Writes all of `bytes` to `fd`, retrying after interrupts; returns 0 or the errno.
int write_all(int fd, std::string_view bytes) {
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            return errno;
        }
        written += static_cast<std::size_t>(n);
    }
    return 0;
}

/// Writes into an existing target that is not a regular file (/dev/stdout, a pipe, /dev/full):
/// renaming a temporary over it would replace the device or pipe with a plain file.
bool write_through(const std::string& path, std::string_view bytes, std::string& error) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
        error = "cannot write '" + path + "': " + std::strerror(errno);
        return false;
    }
    int code = write_all(fd, bytes);
    if (::close(fd) != 0 && code == 0) {
        code = errno;
    }
    if (code != 0) {
        error = "cannot write '" + path + "': " + std::strerror(code);
        return false;
    }
    return true;
}

} // namespace

bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error) {
    struct stat target {};
    if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) {
        if (S_ISDIR(target.st_mode)) {
            error = "cannot write '" + path + "': it is a folder";
            return false;
        }
        return write_through(path, bytes, error);
    }
    const std::size_t slash = path.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    std::string temporary = (slash == std::string::npos ? std::string() : folder) + "." + base +
                            ".tmp-XXXXXX";
    const int fd = mkstemp(temporary.data());
    if (fd < 0) {
        error = "cannot write '" + path + "': " + std::strerror(errno);
        return false;
    }
    auto fail = [&](int code) {
        error = "cannot write '" + path + "': " + std::strerror(code);
        ::close(fd);
        std::remove(temporary.c_str());
        return false;
    };
    if (const int code = write_all(fd, bytes); code != 0) {
        return fail(code);
    }
    if (::fsync(fd) != 0 && errno != EINVAL) {
        return fail(errno);
    }
    // mkstemp creates 0600; give the file the usual permissions.
    ::fchmod(fd, 0644);
    if (::close(fd) != 0) {
        const int code = errno;
        std::remove(temporary.c_str());
        error = "cannot write '" + path + "': " + std::strerror(code);
        return false;
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int code = errno;
        std::remove(temporary.c_str());
        error = "cannot write '" + path + "': " + std::strerror(code);
        return false;
    }
    return true;
}

} // namespace hf
