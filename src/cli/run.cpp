// brougham::cli::run (brougham/cli/run.hpp): parses arguments, runs one subcommand, maps errors
// to exit codes. Everything else lives in brougham_core.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>
#include <vector>

#include "brougham/cli/run.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/version.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"

namespace brougham::cli {

void print_warning(const std::string& message) {
    std::cerr << "brougham: warning: " << message << '\n';
}
void print_error(const std::string& message) {
    std::cerr << "brougham: error: " << message << '\n';
}

int run(int argc, char** argv, const ShaderRegistry& shaders) {
    CLI::App app{"brougham: a CPU software rasterizer"};
    app.set_version_flag("--version", std::string("brougham ") + brougham::version);
    app.require_subcommand(0, 1);
    const std::vector<Subcommand> subcommands = add_all_commands(app, shaders);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 64; // every usage error is 64 (EX_USAGE)
    }
    for (const Subcommand& s : subcommands) {
        if (!s.app->parsed()) continue;
        try {
            return s.action();
        } catch (const brougham::Error& e) {
            print_error(e.what());
            return 1;
        } catch (const std::bad_alloc&) {
            // The budget (--memory-limit) refuses what the input asks for before it is
            // allocated; this is the last line of defence, still one line.
            print_error("out of memory (a smaller --memory-limit refuses such an input before "
                        "it allocates)");
            return 1;
        } catch (const std::exception& e) {
            print_error(e.what());
            return 1;
        }
    }
    std::cout << app.help();
    return 0;
}

} // namespace brougham::cli
