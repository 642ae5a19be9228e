#include "cli/commands.hpp"

namespace brougham::cli {

// Add a subcommand: declare its add_<name>_command here and push it below.
Subcommand add_render_command(CLI::App& app, const ShaderRegistry& shaders);
Subcommand add_check_command(CLI::App& app, const ShaderRegistry& shaders);
Subcommand add_bench_command(CLI::App& app, const ShaderRegistry& shaders);
Subcommand add_compare_command(CLI::App& app);
Subcommand add_quat_command(CLI::App& app);

std::vector<Subcommand> add_all_commands(CLI::App& app, const ShaderRegistry& shaders) {
    std::vector<Subcommand> all;
    all.push_back(add_compare_command(app));
    all.push_back(add_quat_command(app));
    all.push_back(add_render_command(app, shaders));
    all.push_back(add_check_command(app, shaders));
    all.push_back(add_bench_command(app, shaders));
    return all;
}

} // namespace brougham::cli
