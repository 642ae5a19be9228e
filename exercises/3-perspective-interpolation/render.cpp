// Exercise 3's scene drawn with the student's interpolation giving every varying at every
// pixel (depth, coverage and the texture's mip level stay brougham's):
//     exercise_3_render scene.toml out.png
#include "perspective_correct.hpp"
#include "render_exercise.hpp"

int main(int argc, char** argv) {
    exercise::RenderSetup setup;
    setup.hooks.raster.perspective_correct = student::perspective_correct;
    return exercise::render_exercise(argc, argv, setup);
}
