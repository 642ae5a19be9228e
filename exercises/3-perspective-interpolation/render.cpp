// Exercise 3's scene drawn with the student's interpolation giving every varying at every
// pixel (coverage and depth stay brougham's); its floor is the "checker" shader
// (checker_shader.hpp):
//     exercise_3_render scene.toml out.png
#include "checker_shader.hpp"
#include "perspective_correct.hpp"
#include "render_exercise.hpp"

int main(int argc, char** argv) {
    exercise::RenderSetup setup;
    setup.hooks.raster.perspective_correct = student::perspective_correct;
    setup.shaders.add<exercise::CheckerShader>("checker", exercise::CheckerShader::schema());
    return exercise::render_exercise(argc, argv, setup);
}
