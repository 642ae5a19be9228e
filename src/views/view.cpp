#include "brougham/views/view.hpp"

#include <cmath>

#include "brougham/render/rasterizer_choice.hpp"
#include "brougham/shading/barycentric_view_shader.hpp"
#include "brougham/shading/uv_view_shader.hpp"
#include "brougham/views/depth_view.hpp"
#include "brougham/views/overdraw_view.hpp"
#include "brougham/views/tiles_view.hpp"
#include "brougham/views/wireframe_view.hpp"

namespace brougham {

void check_view_attributes(View view, const Scene& scene, const SceneAssets& assets,
                           Diagnostics& diagnostics) {
    if (view != View::uv) return;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (assets.objects[i].mesh->uvs.empty())
            diagnostics.warn(FileLoc{assets.objects[i].mesh->path.string()},
                             "--view uv: the mesh has no texture coordinates; drawn as (0, 0)");
}

namespace {

// Every object through one view shader (whole meshes: materials play no part).
template <class Rasterizer>
void draw_with_view_shader(Rasterizer& rasterizer, View view, const Scene& scene,
                           const SceneAssets& assets, Framebuffer& fb, raster::DrawStats& stats) {
    const glm::mat4 clip_from_world =
        scene.camera.clip_from_world(float(fb.width()) / float(fb.height()));
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Mesh& mesh = *assets.objects[i].mesh;
        const glm::mat4 world_from_object =
            world_from_object_of(scene.objects[i], assets.objects[i]);
        const raster::DrawSettings settings =
            draw_settings_of(scene.objects[i], world_from_object, i);
        const glm::mat4 clip_from_object = clip_from_world * world_from_object;
        if (view == View::uv)
            rasterizer.draw(mesh, UvViewShader{clip_from_object}, settings, fb, stats);
        else
            rasterizer.draw(barycentric_mesh(mesh), BarycentricViewShader{clip_from_object},
                            settings, fb, stats);
    }
}

bool is_png(const std::filesystem::path& path) {
    return image_format_of(path) == ImageFormat::png;
}

// A raw view picture: 8-bit PNG as is, or into another format's linear channels.
WriteSummary write_raw(const ViewImage& view, Image image, const std::filesystem::path& output) {
    if (is_png(output))
        return write_png_rgb8(view.pixels, view.width, view.height, output, PixelEncoding::raw);
    const std::size_t n = std::size_t(view.width) * std::size_t(view.height);
    image.width = view.width, image.height = view.height;
    image.color = view.pixels;
    image.coverage.assign(n, 1.0f);
    image.depth.assign(n, INFINITY);
    image.aovs.clear();
    return write_image(image, output);
}

} // namespace

void render_view(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 Framebuffer& fb, raster::DrawStats& stats) {
    if (view != View::uv && view != View::barycentric) {
        renderer.render(scene, assets, fb, stats,
                        view == View::normals ? ShadingOverride::normals
                                              : renderer.settings().shading);
        return;
    }
    fb.clear(glm::vec4(scene.image.background, 1.0f));
    with_chosen_rasterizer(renderer, [&](auto& rasterizer) {
        draw_with_view_shader(rasterizer, view, scene, assets, fb, stats);
    });
}

void render_view(View view, const Scene& scene, const SceneAssets& assets,
                 const RenderSettings& settings, Framebuffer& fb, raster::DrawStats& stats) {
    SceneRenderer renderer(settings);
    render_view(view, scene, assets, renderer, fb, stats);
}

WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const Framebuffer& fb, const Image& image,
                        const std::filesystem::path& output) {
    const int w = fb.width(), h = fb.height();
    switch (view) {
    case View::shaded:
        return write_image(image, output);
    case View::overdraw:
        write_png_gray8(overdraw_view(fb), w, h, output);
        return {};
    case View::overdraw_heat:
        return write_raw(overdraw_heat_view(fb), image, output);
    case View::depth:
        return write_raw({w, h, depth_view(image)}, image, output);
    case View::normals:
    case View::uv:
    case View::barycentric:
        if (is_png(output)) return write_png_rgb8(image.color, w, h, output, PixelEncoding::raw);
        return write_image(image, output);
    case View::wireframe: {
        Image wired = image; // the edges go over a copy: `image` is the caller's, reused
        draw_wireframe(scene_edges(scene, assets, w, h), wire_color, wired);
        return write_image(wired, output);
    }
    case View::tiles:
        return write_raw(tiles_view(tile_triangle_counts(scene, assets, w, h), w, h), image,
                         output);
    }
    return {};
}

} // namespace brougham
