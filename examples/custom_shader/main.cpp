// my_brougham: brougham's whole command line (render, check, compare, bench, quat) with one
// more shader its scenes may name: material = { shading = "toon", bands = 4 }.
#include <brougham/cli/run.hpp>
#include <brougham/render/shader_registry.hpp>

#include "toon_shader.hpp"

int main(int argc, char** argv) {
    brougham::ShaderRegistry shaders; // the built-in shaders
    shaders.add<ToonShader>("toon", ToonShader::schema());
    return brougham::cli::run(argc, argv, shaders);
}
