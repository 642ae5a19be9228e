#pragma once
// Errors and warnings that point at the spot: `file:line:col: what`.
//
// Library code reports bad input by throwing brougham::Error (with the location it knows) and
// tolerable defects through a Diagnostics sink passed in by the caller. There is no global
// state: the command line owns the sink and decides where messages go.

#include <stdexcept>
#include <string>
#include <vector>

namespace brougham {

// A position in an input file; line and column are 1-based, 0 when unknown.
struct FileLoc {
    std::string file;
    int line = 0;
    int column = 0;

    // "file", "file:line" or "file:line:col", whichever is known.
    std::string to_string() const;
};

// Bad input or a failed operation. what() is "<file>[:<line>[:<col>]]: <message>".
class Error : public std::runtime_error {
public:
    Error(FileLoc where, const std::string& message);
    explicit Error(const std::string& message); // no location (an argument, say)
    const FileLoc& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    FileLoc where_;
    std::string message_;
};

// Collects warnings. Under `strict`, a warning is an Error instead.
class Diagnostics {
public:
    explicit Diagnostics(bool strict = false)
        : strict_(strict) {}

    // Records "<loc>: <message>" (or throws Error under strict).
    void warn(const FileLoc& where, const std::string& message);
    void warn(const std::string& message); // no location

    bool strict() const { return strict_; }
    const std::vector<std::string>& warnings() const { return warnings_; }

    // Returns the warnings recorded since the last call and forgets them (the CLI prints them
    // as they come).
    std::vector<std::string> take_warnings();

private:
    bool strict_;
    std::vector<std::string> warnings_;
};

} // namespace brougham
