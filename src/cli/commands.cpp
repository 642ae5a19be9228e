#include "cli/commands.hpp"

namespace brougham::cli {

// Add a subcommand: declare its add_<name>_command here and push it below.
Subcommand add_render_command(CLI::App& app);
Subcommand add_check_command(CLI::App& app);
Subcommand add_bench_command(CLI::App& app);
Subcommand add_compare_command(CLI::App& app);
Subcommand add_quat_command(CLI::App& app);

std::vector<Subcommand> add_all_commands(CLI::App& app) {
    std::vector<Subcommand> all;
    all.push_back(add_compare_command(app));
    all.push_back(add_quat_command(app));
    all.push_back(add_render_command(app));
    all.push_back(add_check_command(app));
    all.push_back(add_bench_command(app));
    return all;
}

} // namespace brougham::cli
