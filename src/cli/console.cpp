#include "cli/console.hpp"

#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace brougham::cli {

Console::Console(Verbosity verbosity)
    : Console(verbosity, isatty(STDERR_FILENO) == 1) {}

Console::Console(Verbosity verbosity, bool terminal)
    : verbosity_(verbosity)
    , terminal_(terminal) {}

Console::~Console() {
    end_progress();
}

void Console::write(const std::string& text) {
    end_progress();
    std::cerr << text << '\n' << std::flush;
}

void Console::error(const std::string& message) {
    write("brougham: error: " + message);
}

void Console::warning(const std::string& message) {
    if (!quiet()) write("brougham: warning: " + message);
}

void Console::line(const std::string& text) {
    if (!quiet()) write(text);
}

void Console::detail(const std::string& text) {
    if (verbose()) write(text);
}

void Console::progress(const std::string& text) {
    if (!terminal_ || quiet()) return;
    // \r to the line's start, ESC[K erases to its end: the new text replaces the old.
    std::cerr << "\r\033[K" << text << std::flush;
    progress_shown_ = true;
}

void Console::end_progress() {
    if (!progress_shown_) return;
    std::cerr << "\r\033[K" << std::flush;
    progress_shown_ = false;
}

std::string progress_bar(const std::string& label, std::size_t done, std::size_t total,
                         std::size_t width) {
    const std::size_t filled = total == 0 ? width : std::min(width, done * width / total);
    return label + " " + std::to_string(done) + "/" + std::to_string(total) + " [" +
           std::string(filled, '#') + std::string(width - filled, ' ') + "]";
}

std::string seconds_text(double seconds) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer,
                  seconds < 1 ? "%.2f s" : (seconds < 60 ? "%.1f s" : "%.0f s"), seconds);
    return buffer;
}

std::string ms_text(double ms) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f ms", ms);
    return buffer;
}

} // namespace brougham::cli
