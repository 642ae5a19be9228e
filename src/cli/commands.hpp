#pragma once
// The list of subcommands; each is defined in its own src/cli/<name>_command.cpp. Those that
// parse and draw scenes (render, check, bench) use the registry given, which must outlive them.

#include <vector>

#include "cli/command.hpp"

namespace brougham {
class ShaderRegistry;
}

namespace brougham::cli {

std::vector<Subcommand> add_all_commands(CLI::App& app, const ShaderRegistry& shaders);

} // namespace brougham::cli
