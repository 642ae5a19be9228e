#include "brougham/views/view.hpp"

#include <algorithm>
#include <cmath>

#include "brougham/render/rasterizer_choice.hpp"
#include "brougham/shading/barycentric_view_shader.hpp"
#include "brougham/shading/uv_view_shader.hpp"
#include "brougham/views/depth_view.hpp"
#include "brougham/views/overdraw_view.hpp"
#include "brougham/views/tiles_view.hpp"
#include "brougham/views/wireframe_view.hpp"

namespace brougham {

const char* view_name(View view) {
    switch (view) {
    case View::shaded:
        return "shaded";
    case View::depth:
        return "depth";
    case View::normals:
        return "normals";
    case View::overdraw:
        return "overdraw";
    case View::overdraw_heat:
        return "overdraw-heat";
    case View::uv:
        return "uv";
    case View::barycentric:
        return "barycentric";
    case View::wireframe:
        return "wireframe";
    case View::tiles:
        return "tiles";
    }
    return "?";
}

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

// A data view's picture as an image of the frame (view.hpp): its colours raw, without exposure,
// and the frame's coverage and depth as A and Z; rows beyond the frame (overdraw-heat's legend)
// get A 1 and Z +inf.
Image data_image(const Image& frame, int width, int height, std::vector<glm::vec3> pixels) {
    Image out;
    out.width = width;
    out.height = height;
    out.color = std::move(pixels);
    out.world_to_camera = frame.world_to_camera;
    out.world_to_ndc = frame.world_to_ndc;
    out.scene_path = frame.scene_path;
    out.metadata = frame.metadata;
    out.encoding = PixelEncoding::raw;
    out.exposure = 0;
    const std::size_t n = std::size_t(width) * std::size_t(height);
    out.coverage.assign(n, 1.0f);
    out.depth.assign(n, INFINITY);
    if (width == frame.width && !frame.coverage.empty() && !frame.depth.empty()) {
        const std::size_t rows = std::size_t(std::min(height, frame.height));
        std::copy_n(frame.coverage.begin(), rows * std::size_t(width), out.coverage.begin());
        std::copy_n(frame.depth.begin(), rows * std::size_t(width), out.depth.begin());
    }
    return out;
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
    case View::overdraw: {
        const std::vector<std::uint8_t> counts = overdraw_view(fb);
        if (is_png(output)) {
            write_png_gray8(counts, w, h, output, image.metadata);
            return {};
        }
        std::vector<glm::vec3> grey(counts.size());
        for (std::size_t i = 0; i < counts.size(); ++i) grey[i] = glm::vec3(float(counts[i]) / 255);
        return write_image(data_image(image, w, h, std::move(grey)), output);
    }
    case View::overdraw_heat: {
        ViewImage heat = overdraw_heat_view(fb);
        return write_image(data_image(image, heat.width, heat.height, std::move(heat.pixels)),
                           output);
    }
    case View::depth:
        return write_image(data_image(image, w, h, depth_view(image)), output);
    case View::normals:
    case View::uv:
    case View::barycentric:
        return write_image(data_image(image, w, h, image.color), output);
    case View::wireframe: {
        Image wired = image; // the edges go over a copy: `image` is the caller's, reused
        draw_wireframe(scene_edges(scene, assets, w, h), wire_color, wired);
        return write_image(wired, output);
    }
    case View::tiles: {
        ViewImage tiles = tiles_view(tile_triangle_counts(scene, assets, w, h), w, h);
        return write_image(data_image(image, w, h, std::move(tiles.pixels)), output);
    }
    }
    return {};
}

} // namespace brougham
