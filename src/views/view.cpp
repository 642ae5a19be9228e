#include "brougham/views/view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/matrix.hpp>

#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/shading/barycentric_view_shader.hpp"
#include "brougham/shading/uv_view_shader.hpp"
#include "views/digit_font.hpp"
#include "views/scene_triangles.hpp"

namespace brougham {

std::vector<std::uint8_t> overdraw_view(const Framebuffer& fb) {
    std::vector<std::uint8_t> counts(fb.overdraw().size());
    std::transform(fb.overdraw().begin(), fb.overdraw().end(), counts.begin(),
                   [](std::uint32_t c) { return std::uint8_t(std::min<std::uint32_t>(c, 255)); });
    return counts;
}

std::vector<glm::vec3> depth_view(const Image& image) {
    float nearest = INFINITY, farthest = -INFINITY;
    for (const float d : image.depth)
        if (std::isfinite(d)) nearest = std::min(nearest, d), farthest = std::max(farthest, d);
    const float span = farthest > nearest ? farthest - nearest : 1.0f;
    std::vector<glm::vec3> grey(image.depth.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i < image.depth.size(); ++i) {
        if (!std::isfinite(image.depth[i])) continue;
        const float t = (image.depth[i] - nearest) / span; // 0 nearest, 1 farthest
        grey[i] = glm::vec3((255.0f - 191.0f * t) / 255.0f);
    }
    return grey;
}

glm::vec3 overdraw_heat_color(std::uint32_t count) {
    // Distinct steps rather than a smooth ramp, so a count can be read off the legend exactly.
    static constexpr std::array<glm::vec3, heat_levels> palette{{
        {0.0f, 0.0f, 0.0f}, // 0: nothing drawn
        {0.0f, 0.0f, 0.6f}, // 1: the ideal for an opaque scene
        {0.0f, 0.4f, 1.0f}, // 2
        {0.0f, 0.8f, 0.8f}, // 3
        {0.0f, 0.7f, 0.0f}, // 4
        {0.6f, 0.9f, 0.0f}, // 5
        {1.0f, 0.9f, 0.0f}, // 6
        {1.0f, 0.5f, 0.0f}, // 7
        {0.9f, 0.0f, 0.0f}, // 8
        {1.0f, 1.0f, 1.0f}, // 9 and more
    }};
    return palette[std::min<std::uint32_t>(count, heat_levels - 1)];
}

ViewImage overdraw_heat_view(const Framebuffer& fb) {
    ViewImage out{fb.width(), fb.height() + heat_legend_height, {}};
    out.pixels.resize(std::size_t(out.width) * std::size_t(out.height));
    for (std::size_t i = 0; i < fb.overdraw().size(); ++i)
        out.pixels[i] = overdraw_heat_color(fb.overdraw()[i]);

    // The legend: one cell per level, labelled with its count where the label fits.
    for (int k = 0; k < heat_levels; ++k) {
        const int x0 = k * out.width / heat_levels, x1 = (k + 1) * out.width / heat_levels;
        const glm::vec3 swatch = overdraw_heat_color(std::uint32_t(k));
        for (int y = fb.height(); y < out.height; ++y)
            for (int x = x0; x < x1; ++x)
                out.pixels[std::size_t(y) * std::size_t(out.width) + std::size_t(x)] = swatch;
        const std::string label =
            k == heat_levels - 1 ? std::to_string(k) + "+" : std::to_string(k);
        const int scale = 2, w = views::text_width(label, scale);
        if (w + 4 > x1 - x0) continue;
        const float luma = 0.3f * swatch.r + 0.6f * swatch.g + 0.1f * swatch.b;
        views::draw_text(label, x0 + (x1 - x0 - w) / 2, fb.height() + 3, scale,
                         luma > 0.5f ? glm::vec3(0.0f) : glm::vec3(1.0f), out.pixels, out.width,
                         out.height);
    }
    return out;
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
void draw_with_view_shader(const Rasterizer& rasterizer, View view, const Scene& scene,
                           const SceneAssets& assets, Framebuffer& fb, raster::DrawStats& stats) {
    const glm::mat4 clip_from_world =
        scene.camera.clip_from_world(float(fb.width()) / float(fb.height()));
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Mesh& mesh = *assets.objects[i].mesh;
        const glm::mat4 world_from_object =
            world_from_object_of(scene.objects[i], assets.objects[i]);
        raster::DrawSettings settings;
        settings.cull = face_cull_of(scene.objects[i].cull);
        settings.mirrored = glm::determinant(glm::mat3(world_from_object)) < 0;
        settings.object_id = std::uint32_t(i + 1);
        const glm::mat4 clip_from_object = clip_from_world * world_from_object;
        if (view == View::uv)
            rasterizer.draw(mesh, UvViewShader{clip_from_object}, settings, fb, stats);
        else
            rasterizer.draw(barycentric_mesh(mesh), BarycentricViewShader{clip_from_object},
                            settings, fb, stats);
    }
}

bool is_png(const std::filesystem::path& path) {
    return path.extension() == ".png" || path.extension() == ".PNG";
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

void render_view(View view, const Scene& scene, const SceneAssets& assets,
                 const SceneRenderer& renderer, Framebuffer& fb, raster::DrawStats& stats) {
    if (view != View::uv && view != View::barycentric) {
        renderer.render(scene, assets, fb, stats,
                        view == View::normals ? ShadingOverride::normals
                                              : renderer.settings().shading);
        return;
    }
    fb.clear(glm::vec4(scene.image.background, 1.0f));
    if (const raster::TiledRasterizer* tiled = renderer.tiled_rasterizer())
        draw_with_view_shader(*tiled, view, scene, assets, fb, stats);
    else
        draw_with_view_shader(raster::ReferenceRasterizer{}, view, scene, assets, fb, stats);
}

void render_view(View view, const Scene& scene, const SceneAssets& assets,
                 const RenderSettings& settings, Framebuffer& fb, raster::DrawStats& stats) {
    render_view(view, scene, assets, SceneRenderer(settings), fb, stats);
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
