// The brougham executable: the command line (brougham/cli/run.hpp) with the built-in shaders.
#include "brougham/cli/run.hpp"
#include "brougham/render/shader_registry.hpp"

int main(int argc, char** argv) {
    const brougham::ShaderRegistry shaders;
    return brougham::cli::run(argc, argv, shaders);
}
