#pragma once
// The program each exercise's golden test runs: one frame of a scene, drawn by the reference
// rasterizer with the student's function in its hook (ReferenceHooks, render/scene_renderer.hpp)
// or the student's shader in the registry, written as `view` writes it:
//     exercise_N_render SCENE.toml OUT.png
// Exit 0 when the picture was written, 1 with the reason on stderr when not (a function still
// "not implemented" among them). Compare the picture with the exercise's golden through
// `brougham compare OUT.png golden.png` (the exercise's README gives the thresholds).

#include "brougham/render/scene_renderer.hpp"
#include "brougham/render/shader_registry.hpp"
#include "brougham/views/view.hpp"

namespace exercise {

struct RenderSetup {
    brougham::ReferenceHooks hooks;   // the student's functions, in the reference rasterizer
    brougham::ShaderRegistry shaders; // the built-in shaders, and the student's
    brougham::View view = brougham::View::shaded;
};

int render_exercise(int argc, char** argv, const RenderSetup& setup);

} // namespace exercise
