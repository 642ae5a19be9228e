#pragma once
// Opening an image OpenImageIO decodes from bytes brougham has already read and checked
// (core/regular_file.hpp: a regular file, bounded in size), never from the path itself, and
// keeping the libraries' own stderr lines (libpng's "libpng error: ..." and the like) out of
// the terminal: they are captured and become part of brougham's one-line message.

#include <cstdio>
#include <memory>
#include <string>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

namespace brougham::oiio_plugin {

// While alive, file descriptor 2 goes to an anonymous temporary file; text() is what was
// written there. Restores the real stderr on destruction.
class StderrCapture {
public:
    StderrCapture() {
        std::fflush(stderr);
        file_ = std::tmpfile();
        saved_ = file_ ? ::dup(STDERR_FILENO) : -1;
        if (saved_ >= 0) ::dup2(::fileno(file_), STDERR_FILENO);
    }
    ~StderrCapture() { restore(); }
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;

    // The captured lines joined by "; ", without the trailing newline (empty when none).
    std::string text() {
        restore();
        std::string captured;
        if (!file_) return captured;
        std::rewind(file_);
        char buffer[512];
        std::size_t n;
        while ((n = std::fread(buffer, 1, sizeof buffer, file_)) > 0 && captured.size() < 4096)
            captured.append(buffer, n);
        for (char& c : captured)
            if (c == '\n' || c == '\r') c = ';';
        while (!captured.empty() && (captured.back() == ';' || captured.back() == ' '))
            captured.pop_back();
        std::string joined;
        for (std::size_t i = 0; i < captured.size(); ++i) {
            joined += captured[i];
            if (captured[i] == ';') joined += ' ';
        }
        return joined;
    }

private:
    void restore() {
        if (saved_ < 0) return;
        std::fflush(stderr);
        ::dup2(saved_, STDERR_FILENO);
        ::close(saved_);
        saved_ = -1;
    }
    std::FILE* file_ = nullptr;
    int saved_ = -1;
};

// "reason" with the captured library lines after it, as one line.
inline std::string with_library_lines(std::string reason, const std::string& captured) {
    for (char& c : reason)
        if (c == '\n' || c == '\r') c = ' ';
    while (!reason.empty() && reason.back() == ' ') reason.pop_back();
    if (!captured.empty())
        reason += (reason.empty() ? "" : " (") + captured + (reason.empty() ? "" : ")");
    return reason;
}

} // namespace brougham::oiio_plugin
