#include "cli/commands.hpp"

namespace brougham::cli {

// Add a subcommand: declare its add_<name>_command here and push it below.

std::vector<Subcommand> add_all_commands(CLI::App& app) {
    std::vector<Subcommand> all;
    (void)app;
    return all;
}

} // namespace brougham::cli
