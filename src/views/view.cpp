#include "brougham/views/view.hpp"

#include <cmath>
#include <stdexcept>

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
                           const SceneAssets& assets, const raster::FrameOutputs& outputs,
                           raster::DrawStats& stats) {
    const raster::FrameSpec spec = frame_spec_of(scene, outputs);
    const glm::mat4 clip_from_world =
        scene.camera.clip_from_world(float(spec.width) / float(spec.height));
    rasterizer.begin_frame(spec, outputs);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Mesh& mesh = *assets.objects[i].mesh;
        const glm::mat4 world_from_object =
            world_from_object_of(scene.objects[i], assets.objects[i]);
        const raster::DrawSettings settings =
            draw_settings_of(scene.objects[i], world_from_object, i);
        const glm::mat4 clip_from_object = clip_from_world * world_from_object;
        if (view == View::uv)
            rasterizer.draw(mesh, UvViewShader{clip_from_object}, settings, stats);
        else
            rasterizer.draw(barycentric_mesh(mesh), BarycentricViewShader{clip_from_object},
                            settings, stats);
    }
    rasterizer.end_frame(stats);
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

ViewNeeds view_needs(View view, ImageFormat format) {
    const bool png = format == ImageFormat::png;
    ViewNeeds needs;
    switch (view) {
    case View::shaded:
        needs.rgb8 = png;
        needs.image = !png;
        break;
    case View::overdraw:
        needs.framebuffer = true;
        break;
    case View::overdraw_heat:
        needs.framebuffer = true;
        needs.image = !png;
        break;
    case View::tiles:
        needs.image = !png;
        break;
    case View::depth:
    case View::normals:
    case View::uv:
    case View::barycentric:
    case View::wireframe:
        needs.image = true;
        break;
    }
    return needs;
}

void render_view(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 const FrameBuffers& buffers, raster::DrawStats& stats) {
    if (view != View::uv && view != View::barycentric) {
        renderer.render(scene, assets, buffers, stats,
                        view == View::normals ? ShadingOverride::normals
                                              : renderer.settings().shading);
        return;
    }
    const raster::FrameOutputs outputs = frame_outputs_of(scene, buffers);
    with_chosen_rasterizer(renderer, [&](auto& rasterizer) {
        draw_with_view_shader(rasterizer, view, scene, assets, outputs, stats);
    });
}

void render_view(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 Framebuffer& fb, raster::DrawStats& stats) {
    render_view(view, scene, assets, renderer, FrameBuffers{&fb}, stats);
}

void render_view(View view, const Scene& scene, const SceneAssets& assets,
                 const RenderSettings& settings, Framebuffer& fb, raster::DrawStats& stats) {
    SceneRenderer renderer(settings);
    render_view(view, scene, assets, renderer, fb, stats);
}

WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const Framebuffer& fb, const Image& image,
                        const std::filesystem::path& output) {
    // write_view only reads the buffers it is given.
    return write_view(view, scene, assets,
                      FrameBuffers{const_cast<Framebuffer*>(&fb), const_cast<Image*>(&image)},
                      output);
}

WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const FrameBuffers& buffers, const std::filesystem::path& output) {
    const int w = scene.image.width, h = scene.image.height;
    const ViewNeeds needs = view_needs(view, image_format_of(output));
    if ((needs.framebuffer && !buffers.framebuffer) || (needs.image && !buffers.image) ||
        (needs.rgb8 && !buffers.rgb8))
        throw std::logic_error("write_view: the frame was not resolved into what the view needs");
    const Image no_image;
    const Image& image = buffers.image ? *buffers.image : no_image;
    switch (view) {
    case View::shaded:
        if (needs.rgb8) {
            write_png_rgb8(buffers.rgb8->bytes, w, h, output);
            return {buffers.rgb8->nan_components};
        }
        return write_image(image, output);
    case View::overdraw:
        write_png_gray8(overdraw_view(*buffers.framebuffer), w, h, output);
        return {};
    case View::overdraw_heat:
        return write_raw(overdraw_heat_view(*buffers.framebuffer), image, output);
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
