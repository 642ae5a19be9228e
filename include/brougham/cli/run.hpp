#pragma once
// The brougham command line as a library function: a program that adds its own shaders to a
// registry and calls run() is a whole brougham — render, check, compare, bench and quat, with
// their options, messages and exit codes (README.md, "Command line") — whose scenes may name
// those shaders.
//
//   int main(int argc, char** argv) {
//       brougham::ShaderRegistry shaders;   // the built-in shaders
//       shaders.add<ToonShader>("toon", ToonShader::schema());
//       return brougham::cli::run(argc, argv, shaders);
//   }
//
// Linked as brougham::brougham_cli (find_package(brougham)). The argument parser stays inside
// the library: this header is all a program sees of it.

namespace brougham {

class ShaderRegistry;

namespace cli {

// Parses argv, runs the subcommand it names and returns the process's exit code: 0 on success,
// 64 for a usage error, each subcommand's own codes otherwise; an error escaping a subcommand is
// printed on stderr as "brougham: error: <message>" and returns 1. render, check and bench parse
// scenes against `shaders`' catalog and draw with `shaders`, which must outlive the call.
int run(int argc, char** argv, const ShaderRegistry& shaders);

} // namespace cli
} // namespace brougham
