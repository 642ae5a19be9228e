// brougham::cli::run (brougham/cli/run.hpp), the command line: parses arguments, runs one
// subcommand, maps errors to exit codes: 0 success, 1 bad input (brougham::Error), 64 a usage error
// (every CLI11 error, and UsageError from a command), and each command's own codes (compare and
// check: the verdict). Everything else lives in brougham_core.

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
#include <vector>

#include "brougham/cli/run.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/version.hpp"
#include "brougham/raster/simd_target.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/usage_error.hpp"

namespace brougham::cli {

void print_error(const std::string& message) {
    std::cerr << "brougham: error: " << message << '\n' << std::flush;
}

namespace {

// BROUGHAM_SIMD, when set, forces the SIMD target of every command (raster/simd_target.hpp).
// Returns the usage error's message for a name this build or CPU does not have.
std::string apply_simd_choice() {
    const char* value = std::getenv("BROUGHAM_SIMD");
    if (!value) return {};
    try {
        raster::use_simd_target(value);
    } catch (const std::invalid_argument& e) {
        return std::string("BROUGHAM_SIMD=") + value + ": " + e.what();
    }
    return {};
}

} // namespace

int run(int argc, char** argv, const ShaderRegistry& shaders) {
    if (const std::string bad = apply_simd_choice(); !bad.empty()) {
        print_error(bad);
        return exit_usage;
    }
    CLI::App app{"brougham: a CPU software rasterizer"};
    app.name("brougham");
    app.set_version_flag("--version", std::string("brougham ") + brougham::version);
    app.require_subcommand(0, 1); // none: usage below, exit 64
    app.footer(exit_codes_footer);
    const std::vector<Subcommand> subcommands = add_all_commands(app, shaders);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e); // --help, --version: stdout, exit 0
        print_error(describe_parse_error(e, app));
        return exit_usage;
    }
    for (const Subcommand& s : subcommands) {
        if (!s.app->parsed()) continue;
        try {
            return s.action();
        } catch (const UsageError& e) {
            print_error(e.what());
            return exit_usage;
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
    std::cerr << app.help();
    print_error(no_command_message(app));
    return exit_usage;
}

} // namespace brougham::cli
