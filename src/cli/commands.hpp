#pragma once
// The list of subcommands; each is defined in its own src/cli/<name>_command.cpp.

#include <vector>

#include "cli/command.hpp"

namespace brougham::cli {

std::vector<Subcommand> add_all_commands(CLI::App& app);

} // namespace brougham::cli
