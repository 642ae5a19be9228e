#pragma once
// The views: what `brougham render --view NAME` draws and writes. Every render goes through
// here, the plain image (`shaded`) included; docs/views.md shows each one.
//
//   shaded         the image (sRGB-encoded 8-bit formats, linear EXR);
//   overdraw       fragments per pixel, one byte each (overdraw_view.hpp);
//   overdraw-heat  the same counts in false colour with a legend (overdraw_view.hpp);
//   depth          grey for people from the resolved depth (depth_view.hpp);
//   normals        rendered with the normals shader, (n + 1) / 2 written raw;
//   uv             rendered with UvViewShader: (u − ⌊u⌋, v − ⌊v⌋, 0) written raw; a mesh
//                  without uvs draws (0, 0, 0) and warns once (check_view_attributes);
//   barycentric    rendered with BarycentricViewShader: the perspective-correct barycentric
//                  coordinates (λ0, λ1, λ2) of the mesh triangle as raw RGB;
//   wireframe      the shaded picture with the set-up triangles' edges (wireframe_view.hpp);
//   tiles          set-up triangles per 64×64 tile as a heatmap (tiles_view.hpp).

#include <filesystem>

#include "brougham/core/diagnostics.hpp"
#include "brougham/image/image.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"

namespace brougham {

enum class View {
    shaded,
    depth,
    normals,
    overdraw,
    overdraw_heat,
    uv,
    barycentric,
    wireframe,
    tiles
};

// Warns once per object whose mesh lacks what `view` shows (uv without texture coordinates);
// under --strict that is an error. The view still draws (zeros).
void check_view_attributes(View view, const Scene& scene, const SceneAssets& assets,
                           Diagnostics& diagnostics);

// Which of a frame's buffers (render/scene_renderer.hpp, FrameBuffers) write_view reads for
// `view` written to a file of `format`: a PNG of the image needs only its rgb8 bytes, the
// overdraw views the framebuffer's counts, every other view the resolved image.
struct ViewNeeds {
    bool framebuffer = false, image = false, rgb8 = false;
};
ViewNeeds view_needs(View view, ImageFormat format);

// Draws one frame of what `view` needs — the scene's materials, or the normals, uv or
// barycentric shader on every object — from the scene's background into `buffers`. A
// sequence passes one renderer for all its frames.
void render_view(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 const FrameBuffers& buffers, raster::DrawStats& stats);
void render_view(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 Framebuffer& fb, raster::DrawStats& stats);
void render_view(View view, const Scene& scene, const SceneAssets& assets,
                 const RenderSettings& settings, Framebuffer& fb, raster::DrawStats& stats);

// Writes one frame of `view` (rendered by render_view into the buffers view_needs names) to
// `output`, in the format its extension names (image_format_of, image_io.hpp):
// - shaded: its rgb8 bytes to a PNG, else write_image;
// - wireframe: write_image, as any render;
// - normals, uv, barycentric: their colours raw (round(255·v)) to a PNG, else write_image;
// - depth, overdraw-heat, tiles: their ViewImage raw to a PNG, else as linear colour with
//   coverage 1 and depth +inf through write_image;
// - overdraw: its one-channel PNG, whatever the extension.
// The buffers are only read.
WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const FrameBuffers& buffers, const std::filesystem::path& output);
WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const Framebuffer& fb, const Image& image,
                        const std::filesystem::path& output);

} // namespace brougham
