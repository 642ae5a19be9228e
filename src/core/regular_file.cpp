#include "brougham/core/regular_file.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "brougham/core/diagnostics.hpp"

namespace brougham {

namespace {

const char* kind_of_mode(mode_t mode) {
    if (S_ISREG(mode)) return "a regular file";
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

std::string open_failure(int error) {
    if (error == ENOENT || error == ENOTDIR) return "no such file";
    if (error == EACCES || error == EPERM) return "permission denied";
    if (error == ELOOP) return "too many levels of symbolic links";
    if (error == ENXIO) return "it is a socket or a device without a reader, not a regular file";
    return std::strerror(error);
}

struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

} // namespace

RegularFile read_regular_file(const std::filesystem::path& path, std::string_view what,
                              std::uint64_t max_bytes) {
    const FileLoc where{path.string()};
    const std::string prefix = "cannot read " + std::string(what) + ": ";
    // O_NONBLOCK: opening a FIFO without a writer would otherwise wait forever in open().
    const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) {
        const int error = errno;
        if (error == EISDIR) throw Error(where, prefix + "it is a folder");
        throw Error(where, prefix + open_failure(error));
    }
    struct stat info {};
    if (::fstat(file.fd, &info) != 0) throw Error(where, prefix + std::strerror(errno));
    if (!S_ISREG(info.st_mode)) {
        if (S_ISDIR(info.st_mode)) throw Error(where, prefix + "it is a folder");
        throw Error(where, prefix + "it is " + kind_of_mode(info.st_mode) + ", not a regular file");
    }
    const auto size = static_cast<std::uint64_t>(info.st_size);
    if (size > max_bytes)
        throw Error(where, prefix + "the file is " + std::to_string(size) +
                               " bytes, more than the " + std::to_string(max_bytes) +
                               " bytes allowed (the memory budget)");
    RegularFile result;
    result.identity = {static_cast<std::uint64_t>(info.st_dev),
                       static_cast<std::uint64_t>(info.st_ino)};
    result.bytes.resize(static_cast<std::size_t>(size));
    std::size_t done = 0;
    // Exactly the size fstat gave: a file growing while it is read is cut there; one shrinking
    // is an error rather than a silently short input.
    while (done < result.bytes.size()) {
        const ssize_t n = ::read(file.fd, result.bytes.data() + done, result.bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Error(where, prefix + std::strerror(errno));
        if (n == 0) throw Error(where, prefix + "the file shrank while it was read");
        done += static_cast<std::size_t>(n);
    }
    return result;
}

std::string file_kind(const std::filesystem::path& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return open_failure(errno);
    return kind_of_mode(info.st_mode);
}

} // namespace brougham
