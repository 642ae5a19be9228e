// my_toon: renders a scene whose materials may name the toon shader, into a PNG.
//     my_toon SCENE.toml OUT.png
// The steps are brougham's own for one frame (docs/design.md §2): parse the scene against the
// registry's shaders, load its meshes and materials, draw, resolve, write.
#include <cstdio>
#include <exception>
#include <string>

#include <brougham/assets/mesh_cache.hpp>
#include <brougham/core/diagnostics.hpp>
#include <brougham/frames/frame_render.hpp>
#include <brougham/image/image_io.hpp>
#include <brougham/render/scene_renderer.hpp>
#include <brougham/render/shader_registry.hpp>
#include <brougham/scene/scene_assets.hpp>
#include <brougham/scene/scene_parser.hpp>

#include "toon_shader.hpp"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: my_toon SCENE.toml OUT.png\n");
        return 64;
    }
    try {
        brougham::ShaderRegistry shaders; // the built-in shaders, and now the toon one
        shaders.add<toon::ToonShader>("toon", toon::ToonShader::schema());

        brougham::Diagnostics diagnostics;
        const brougham::Scene scene =
            brougham::parse_scene_file(argv[1], diagnostics, {}, shaders.catalog());
        brougham::MeshCache meshes;
        const brougham::SceneAssets assets =
            brougham::load_scene_assets(scene, meshes, diagnostics);
        for (const std::string& warning : diagnostics.take_warnings())
            std::fprintf(stderr, "my_toon: warning: %s\n", warning.c_str());

        brougham::SceneRenderer renderer(brougham::RenderSettings{}, shaders);
        brougham::Framebuffer framebuffer = brougham::make_framebuffer(scene);
        brougham::raster::DrawStats stats;
        renderer.render(scene, assets, framebuffer, stats);

        brougham::Image image;
        brougham::resolve_frame(framebuffer, scene, image, 0);
        brougham::write_image(image, argv[2]);
        std::printf("my_toon: wrote %s (%llu fragments)\n", argv[2],
                    static_cast<unsigned long long>(stats.fragments));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "my_toon: error: %s\n", e.what());
        return 1;
    }
}
