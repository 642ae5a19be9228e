#pragma once
// Reading an input file without trusting what the path names (docs/robustness.md, "Inputs").
//
// A path may name a FIFO (open() itself blocks until a writer appears), a device (/dev/zero
// never ends), a folder, or a file far larger than anything brougham can hold. So every input
// is read the same way: opened with O_NONBLOCK (a FIFO then opens at once), fstat'ed through
// that descriptor (the object actually opened, after following links), refused unless it is a
// regular file, refused when its size is above the caller's limit, and then read for exactly
// the size fstat gave, never more. The descriptor is closed on every path out.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>

namespace brougham {

// Which file: device and inode of the object a path leads to after following links. Two
// paths with the same identity are the same file (a hard link, a symlink, `a/../b`).
struct FileIdentity {
    std::uint64_t device = 0, inode = 0;
    auto operator<=>(const FileIdentity&) const = default;
};

struct RegularFile {
    std::string bytes;
    FileIdentity identity;
};

inline constexpr std::uint64_t no_size_limit = std::numeric_limits<std::uint64_t>::max();

// The whole content of the regular file `path`. `what` names the file's role in messages
// ("the scene file", "OBJ", "texture"). Throws Error located at `path`:
//   "cannot read <what>: no such file" | "...: permission denied" | "...: it is a folder" |
//   "...: it is a FIFO, not a regular file" | "...: it is a character device, not a regular
//   file" (block device, socket likewise) | "...: the file is N bytes, more than the M bytes
//   allowed (...)" | "...: <strerror>" for any other failure.
RegularFile read_regular_file(const std::filesystem::path& path, std::string_view what,
                              std::uint64_t max_bytes = no_size_limit);

// The kind of the object `path` leads to, for messages: "a folder", "a FIFO", "a character
// device", ..., "a regular file", or "no such file".
std::string file_kind(const std::filesystem::path& path);

} // namespace brougham
