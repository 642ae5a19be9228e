#pragma once
// Usage errors: a command line that cannot be run as written. Each one is printed as one line,
// "brougham: error: <what>", naming the argument, and exits 64 (EX_USAGE) — whether CLI11
// found it while parsing or a command found it afterwards (a --frames range the scene does not
// have, a quat axis that is not three numbers).

#include <stdexcept>
#include <string>

namespace CLI {
class App; // CLI11 is included only where the command line is built or its errors described
class ParseError;
} // namespace CLI

namespace brougham::cli {

inline constexpr int exit_usage = 64;

// Thrown by a command for an argument it cannot use; main() prints it and exits 64.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& message)
        : std::runtime_error(message) {}
};

// CLI11's error in brougham's words, naming the subcommand or option it is about: unknown
// commands and options get a "did you mean", missing values say which, and the validators'
// own messages (option_checks.hpp) pass through as "<option>: <message>".
std::string describe_parse_error(const CLI::ParseError& error, const CLI::App& root);

// The error for `brougham` run without a command.
std::string no_command_message(const CLI::App& root);

} // namespace brougham::cli
