#include "brougham/views/view.hpp"

#include <algorithm>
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

ViewNeeds view_needs(View view, ImageFormat format) {
    ViewNeeds needs;
    if (view == View::shaded && format == ImageFormat::png) {
        needs.rgb8 = true;
        return needs;
    }
    needs.image = true;
    needs.framebuffer = view == View::overdraw || view == View::overdraw_heat;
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
    if (needs.rgb8) { // a PNG of the shaded view
        write_png_rgb8(buffers.rgb8->bytes, w, h, output, buffers.rgb8->metadata);
        return {buffers.rgb8->nan_components};
    }
    const Image& image = *buffers.image;
    switch (view) {
    case View::shaded:
        return write_image(image, output);
    case View::overdraw: {
        const std::vector<std::uint8_t> counts = overdraw_view(*buffers.framebuffer);
        if (is_png(output)) {
            write_png_gray8(counts, w, h, output, image.metadata);
            return {};
        }
        std::vector<glm::vec3> grey(counts.size());
        for (std::size_t i = 0; i < counts.size(); ++i) grey[i] = glm::vec3(float(counts[i]) / 255);
        return write_image(data_image(image, w, h, std::move(grey)), output);
    }
    case View::overdraw_heat: {
        ViewImage heat = overdraw_heat_view(*buffers.framebuffer);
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
