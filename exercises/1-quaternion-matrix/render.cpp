// Exercise 1's scene drawn with the student's rotation matrix for every object's orientation:
//     exercise_1_render scene.toml out.png
#include "render_exercise.hpp"
#include "rotation_matrix.hpp"

int main(int argc, char** argv) {
    exercise::RenderSetup setup;
    setup.hooks.rotation_matrix = student::rotation_matrix;
    return exercise::render_exercise(argc, argv, setup);
}
