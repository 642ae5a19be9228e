#pragma once
// Where the command line's messages go, and how many of them.
//
// stdout is for data only (`--stats`, `--json`, `compare`'s report, `quat`, an image under
// `-o -`); everything said *about* the run goes to stderr, one whole line at a time, flushed
// as it is written, so a CI log shows each line when it happens:
//   - errors, always ("brougham: error: …");
//   - warnings ("brougham: warning: …"), unless quiet;
//   - per-item lines (one per finished frame or scene) and the summary line that ends every
//     command, unless quiet;
//   - details (what was loaded, per-stage timings), only when verbose.
// On a terminal a command may also keep one progress line at the bottom: it is redrawn in
// place, cleared before any other line is written and cleared for good by end_progress() or
// the destructor, so the terminal never keeps a half line (an error thrown mid-run unwinds
// through the destructor before main prints it). Off a terminal there is no progress line.

#include <cstddef>
#include <string>

namespace brougham::cli {

// What a command prints; -q and -v set it (add_verbosity_flags, option_checks.hpp).
enum class Verbosity { quiet, normal, verbose };

class Console {
public:
    // `terminal`: whether stderr is a terminal (isatty), which enables the progress line.
    explicit Console(Verbosity verbosity);
    Console(Verbosity verbosity, bool terminal);
    ~Console();
    Console(const Console&) = delete;
    Console& operator=(const Console&) = delete;

    Verbosity verbosity() const { return verbosity_; }
    bool quiet() const { return verbosity_ == Verbosity::quiet; }
    bool verbose() const { return verbosity_ == Verbosity::verbose; }
    bool terminal() const { return terminal_; }

    void error(const std::string& message);   // "brougham: error: <message>"
    void warning(const std::string& message); // "brougham: warning: <message>", unless quiet
    void line(const std::string& text);       // a per-item or summary line, unless quiet
    void detail(const std::string& text);     // only when verbose

    // Shows `text` as the progress line (a terminal only, unless quiet).
    void progress(const std::string& text);
    // Clears the progress line, if one is shown.
    void end_progress();

private:
    void write(const std::string& text);

    Verbosity verbosity_;
    bool terminal_;
    bool progress_shown_ = false;
};

// "frame 12/60 [#####     ]": a bar of `width` cells, `done` of `total` filled.
std::string progress_bar(const std::string& label, std::size_t done, std::size_t total,
                         std::size_t width = 30);

// Seconds for people: "0.42 s", "3.2 s", "75 s"; milliseconds: "12.3 ms".
std::string seconds_text(double seconds);
std::string ms_text(double ms);

} // namespace brougham::cli
