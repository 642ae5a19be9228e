#include "brougham/core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <random>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "brougham/core/diagnostics.hpp"

namespace brougham {

namespace {

std::string errno_text(int error) {
    return std::strerror(error);
}

std::filesystem::path folder_of(const std::filesystem::path& target) {
    const std::filesystem::path parent = target.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

// A closed file descriptor on every path out of a scope.
struct Descriptor {
    int fd = -1;
    explicit Descriptor(int d)
        : fd(d) {}
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
};

} // namespace

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)) {
    const FileLoc where{target_.string()};
    if (target_.filename().empty()) throw Error(where, "not a file name");
    const std::filesystem::path folder = folder_of(target_);

    // O_EXCL with a random name instead of mkstemp: mkstemp creates mode 0600, and the image
    // must end up with the permissions any other new file would get.
    std::random_device entropy;
    std::uniform_int_distribution<unsigned> digit(0, 35);
    const char* alphabet = "0123456789abcdefghijklmnopqrstuvwxyz";
    // The name stays within NAME_MAX (255 bytes) for any legal target name: a long stem is cut
    // (at a UTF-8 character boundary), and an "extension" too long to name a format is left out.
    std::string stem = target_.stem().string();
    std::string extension = target_.extension().string();
    if (extension.size() > 32) extension.clear();
    const std::size_t fixed = 1 + 1 + 8 + 4 + extension.size(); // ".", ".", random, ".tmp"
    if (stem.size() + fixed > 255) {
        stem.resize(255 - fixed);
        while (!stem.empty() && (static_cast<unsigned char>(stem.back()) & 0xC0) == 0x80)
            stem.pop_back();
        if (!stem.empty() && static_cast<unsigned char>(stem.back()) >= 0xC0) stem.pop_back();
    }
    for (int attempt = 0; attempt < 64; ++attempt) {
        std::string name(1, '.');
        name += stem;
        name += '.';
        for (int i = 0; i < 8; ++i) name += alphabet[digit(entropy)];
        name += ".tmp";
        name += extension;
        std::filesystem::path candidate = folder / name;
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            temp_path_ = std::move(candidate);
            return;
        }
        if (errno == EEXIST) continue;
        const int error = errno;
        if (error == ENOENT)
            throw Error(where, "cannot write: the folder '" + folder.string() +
                                   "' does not exist (create it first)");
        if (error == ENOTDIR)
            throw Error(where, "cannot write: '" + folder.string() + "' is not a folder");
        throw Error(where,
                    "cannot create a file in '" + folder.string() + "': " + errno_text(error));
    }
    throw Error(where, "cannot create a unique temporary file in '" + folder.string() + "'");
}

AtomicFile::~AtomicFile() {
    if (!committed_) remove_temp();
}

void AtomicFile::remove_temp() noexcept {
    if (temp_path_.empty()) return;
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
}

void AtomicFile::fail(const std::string& what) {
    remove_temp();
    throw Error(FileLoc{target_.string()}, what);
}

void AtomicFile::write(std::span<const std::byte> bytes) {
    Descriptor file(::open(temp_path_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC));
    if (file.fd < 0) fail("cannot open the temporary file: " + errno_text(errno));
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(file.fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail("write failed: " + errno_text(n < 0 ? errno : ENOSPC));
        done += std::size_t(n);
    }
}

void AtomicFile::commit() {
    if (committed_) return;
    // Flush the content before the rename makes it visible, so a crash leaves old or new.
    {
        Descriptor file(::open(temp_path_.c_str(), O_RDONLY | O_CLOEXEC));
        if (file.fd < 0) fail("cannot reopen the temporary file: " + errno_text(errno));
        if (::fsync(file.fd) != 0) fail("fsync failed: " + errno_text(errno));
    }
    if (::rename(temp_path_.c_str(), target_.c_str()) != 0) {
        const int error = errno;
        if (error == EISDIR) fail("cannot replace a folder with a file");
        fail("cannot rename the temporary file over it: " + errno_text(error));
    }
    committed_ = true;
    // Make the rename itself durable; failure here cannot be undone, and the file is complete.
    Descriptor folder(::open(folder_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (folder.fd >= 0) (void)::fsync(folder.fd);
}

void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& temp)>& write_to) {
    AtomicFile file(target);
    try {
        write_to(file.temp_path());
    } catch (const Error&) {
        throw; // ~AtomicFile removes the temporary file
    } catch (const std::exception& e) {
        file.fail(e.what());
    }
    file.commit();
}

void write_file_atomically(const std::filesystem::path& target, std::span<const std::byte> bytes) {
    AtomicFile file(target);
    file.write(bytes);
    file.commit();
}

} // namespace brougham
