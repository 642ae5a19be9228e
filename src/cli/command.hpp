#pragma once
// How a subcommand plugs into the command line: each src/cli/<name>_command.cpp defines one
// add_<name>_command(app) that registers its CLI11 subcommand and returns the function to run
// when it was chosen. The function returns the exit code; main() prints what escapes it as
// "brougham: error: ..." with exit code 64 for a UsageError (usage_error.hpp) and 1 for any
// other error.

#include <functional>
#include <string>

namespace CLI {
class App; // only pointed to here: the files that build the command line include CLI11
} // namespace CLI

namespace brougham::cli {

using CommandAction = std::function<int()>;

struct Subcommand {
    CLI::App* app = nullptr;
    CommandAction action;
};

// Prints "brougham: error: <message>" on stderr (commands use their Console, console.hpp).
void print_error(const std::string& message);

// The exit codes of every subcommand, for `brougham --help` (README.md has the same table).
inline constexpr const char* exit_codes_footer = R"(Exit codes:
  0    success; compare and check: PASS
  1    render, bench, quat: bad input (a scene, mesh or texture that cannot be used, an
       output that cannot be written); compare and check: WARNING
  2    compare, check: FAILURE (check: a missing golden too)
  3    compare, check: size or channel MISMATCH
  4    compare, check: FILE ERROR (an image, scene or folder that cannot be read)
  64   usage error: an unknown command or option, a bad or missing argument
  128+N  stopped by signal N: 130 SIGINT (Ctrl-C), 143 SIGTERM, 129 SIGHUP; render and
       check abandon the frame in progress, and every frame on disk is whole)";

} // namespace brougham::cli
