#include "render_exercise.hpp"

#include <cstdio>
#include <exception>
#include <string>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/frames/frame_render.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"

namespace exercise {

int render_exercise(int argc, char** argv, const RenderSetup& setup) {
    const char* program = argc > 0 ? argv[0] : "exercise";
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s SCENE.toml OUT.png\n", program);
        return 64;
    }
    try {
        brougham::Diagnostics diagnostics;
        const brougham::Scene scene =
            brougham::parse_scene_file(argv[1], diagnostics, {}, setup.shaders.catalog());
        brougham::MeshCache meshes;
        const brougham::SceneAssets assets =
            brougham::load_scene_assets(scene, meshes, diagnostics);
        for (const std::string& warning : diagnostics.take_warnings())
            std::fprintf(stderr, "%s: warning: %s\n", program, warning.c_str());
        brougham::RenderSettings settings;
        settings.rasterizer = brougham::RasterizerKind::reference;
        settings.reference_hooks = setup.hooks;
        brougham::SceneRenderer renderer(settings, setup.shaders);
        brougham::Framebuffer framebuffer = brougham::make_framebuffer(scene);
        brougham::Image image;
        brougham::Rgb8Image rgb8;
        const brougham::FrameBuffers buffers{&framebuffer, &image, &rgb8}; // what any view needs
        brougham::raster::DrawStats stats;
        const brougham::Scene posed =
            brougham::draw_frame(setup.view, scene, assets, renderer, 0, buffers, stats);
        brougham::write_view(setup.view, posed, assets, buffers, argv[2]);
        std::printf("%s: wrote %s\n", program, argv[2]);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", program, e.what());
        return 1;
    }
}

} // namespace exercise
