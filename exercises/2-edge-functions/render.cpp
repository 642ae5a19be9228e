// Exercise 2's scene drawn with the student's edge functions and fill rule deciding coverage,
// written as the overdraw view (fragments per pixel, one byte each):
//     exercise_2_render scene.toml out.png
#include "edge_function.hpp"
#include "render_exercise.hpp"

int main(int argc, char** argv) {
    exercise::RenderSetup setup;
    setup.hooks.raster.edge_function = student::edge_function;
    setup.hooks.raster.is_top_left = student::is_top_left;
    setup.view = brougham::View::overdraw;
    return exercise::render_exercise(argc, argv, setup);
}
