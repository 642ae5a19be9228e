// Exercise 4's scene, whose materials name "my-blinn-phong": the student's shader, added to the
// registry beside the built-in ones:
//     exercise_4_render scene.toml out.png
#include "my_blinn_phong.hpp"
#include "render_exercise.hpp"

int main(int argc, char** argv) {
    exercise::RenderSetup setup;
    setup.shaders.add<student::MyBlinnPhong>("my-blinn-phong");
    return exercise::render_exercise(argc, argv, setup);
}
