// The brougham command line: parses arguments, runs one subcommand, maps errors to exit codes.
// Everything else lives in brougham_core.

#include <CLI/CLI.hpp>

#include <iostream>

#include "brougham/version.hpp"

int main(int argc, char** argv) {
    CLI::App app{"brougham: a CPU software rasterizer"};
    app.set_version_flag("--version", std::string("brougham ") + brougham::version);
    app.require_subcommand(0, 1);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 64; // usage errors are 64 (EX_USAGE)
    }
    if (argc == 1) std::cout << app.help();
    return 0;
}
