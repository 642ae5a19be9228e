#pragma once
// How a subcommand plugs into the command line: each src/cli/<name>_command.cpp defines one
// add_<name>_command(app) that registers its CLI11 subcommand and returns the function to run
// when it was chosen. The function returns the exit code; brougham::Error escaping it is
// printed by main() as "brougham: error: ..." with exit code 1.

#include <CLI/CLI.hpp>

#include <functional>

namespace brougham::cli {

using CommandAction = std::function<int()>;

struct Subcommand {
    CLI::App* app = nullptr;
    CommandAction action;
};

// Prints "brougham: warning: <message>" / "brougham: error: <message>" on stderr.
void print_warning(const std::string& message);
void print_error(const std::string& message);

} // namespace brougham::cli
