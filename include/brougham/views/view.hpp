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

// The view's name as --view spells it: "shaded", "overdraw-heat", …
const char* view_name(View view);

// Warns once per object whose mesh lacks what `view` shows (uv without texture coordinates);
// under --strict that is an error. The view still draws (zeros).
void check_view_attributes(View view, const Scene& scene, const SceneAssets& assets,
                           Diagnostics& diagnostics);

// Which of a frame's buffers (render/scene_renderer.hpp, FrameBuffers) write_view reads for
// `view` written to a file of `format`: a PNG of the shaded view needs only its rgb8 bytes;
// every other view needs the resolved image (its coverage, depth and metadata), the overdraw
// views the framebuffer's counts as well.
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
// `output`, in the format its extension names (image_format_of, image_io.hpp; an unknown
// extension is refused with its Error), with the metadata of the image (or, for a PNG of the
// shaded view, of the rgb8 bytes):
// - shaded: its rgb8 bytes to a PNG; shaded and wireframe otherwise write_image, as any render
//   (sRGB 8-bit, linear float);
// - every other view is data and written raw: an 8-bit format (PNG, JPEG, BMP, TGA, PPM) holds
//   round(255·v) without exposure or sRGB, a float format (EXR, TIFF, HDR) v itself. normals,
//   uv and barycentric write their colours, depth, overdraw-heat and tiles their ViewImage;
//   overdraw writes a one-channel PNG (the code is the count), or in another format grey RGB
//   of count/255 (in an 8-bit format the same codes);
// - an EXR of any view carries the frame's coverage as A and its planar depth as Z (+inf where
//   nothing was drawn), as the shaded EXR does; the rows of overdraw-heat's legend, below the
//   frame, have A = 1 and Z = +inf.
// The buffers are only read.
WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const FrameBuffers& buffers, const std::filesystem::path& output);
WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const Framebuffer& fb, const Image& image,
                        const std::filesystem::path& output);

} // namespace brougham
