#pragma once
// Writing a file so that nobody ever sees half of it (docs/robustness.md, "Safe outputs").
//
// The new content goes to a fresh temporary file in the target's own folder (same file
// system, so the final rename is atomic), is flushed to disk (fsync), and is then renamed over
// the target. Until commit() succeeds the target is untouched; on any failure the temporary
// file is removed and brougham::Error is thrown naming the target path and the reason. The
// folder is never created: a missing folder is an error, as a typo in `-o` should be.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

namespace brougham {

// A temporary file next to `target`, renamed over it by commit(). Not copyable; the destructor
// removes the temporary file unless commit() succeeded.
class AtomicFile {
public:
    // Creates the temporary file (`.<name>.<random>.tmp<extension>`, keeping the extension so
    // format-sniffing writers choose the right format; <name> cut so that the whole stays within
    // 255 bytes) with the usual permissions (0666 less the umask). Throws Error when the folder
    // is missing, not a folder or not writable.
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& target() const { return target_; }
    // Where to write the content (by name, e.g. for a library that opens files itself).
    const std::filesystem::path& temp_path() const { return temp_path_; }

    // Replaces the temporary file's content with `bytes` (write(2) in a loop; a short write
    // such as a full disk is an Error).
    void write(std::span<const std::byte> bytes);

    // fsyncs the temporary file, renames it over the target and fsyncs the folder. Throws
    // Error (and removes the temporary file) on failure. Call at most once.
    void commit();

    // Throws Error("<target>: <what>") after removing the temporary file; for writers that
    // detect their own failures.
    [[noreturn]] void fail(const std::string& what);

private:
    void remove_temp() noexcept;

    std::filesystem::path target_;
    std::filesystem::path temp_path_;
    bool committed_ = false;
};

// The whole protocol for a writer that produces its content through a file name: creates the
// temporary file, calls write_to(temp_path) (which may throw; brougham::Error is passed on,
// other exceptions become Error naming the target), and commits.
void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& temp)>& write_to);

// The same for content already in memory.
void write_file_atomically(const std::filesystem::path& target, std::span<const std::byte> bytes);

} // namespace brougham
