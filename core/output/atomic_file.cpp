#include "output/atomic_file.hpp"

#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "errors.hpp"

namespace swell {

namespace {

// Writes every byte to `fd`, going on after a write cut short by a signal.
bool write_all(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& file, const std::string& contents,
                           Sync sync) {
    std::filesystem::path temporary = file;
    temporary += ".tmp";
    // POSIX calls rather than a stream: a stream cannot fsync.
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw RunError("cannot write " + temporary.string() + ": " + std::strerror(errno));
    const bool written = write_all(fd, contents.data(), contents.size());
    const int write_errno = errno;
    // With Sync::to_disk the data is on the disk before the new name points at it.
    const bool synced = written && (sync == Sync::none || ::fsync(fd) == 0);
    const int sync_errno = errno;
    ::close(fd);
    if (!written || !synced) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw RunError("writing " + temporary.string() + " failed (disk full?): " +
                       std::strerror(written ? sync_errno : write_errno));
    }
    std::error_code ec;
    std::filesystem::rename(temporary, file, ec);
    if (ec)
        throw RunError("cannot rename " + temporary.string() + " to " + file.string() + ": " +
                       ec.message());
}

std::optional<std::string> read_whole_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return std::nullopt;
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return std::move(bytes).str();
}

}  // namespace swell
