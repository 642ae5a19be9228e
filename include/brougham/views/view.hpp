#pragma once
// Debug views: the framebuffer's data drawn for people or written raw for programs.
// `brougham render --view NAME`; docs/views.md shows each one.
//
//   shaded         the image (sRGB-encoded PNG, linear EXR);
//   overdraw       one byte per pixel: the number of fragments that passed coverage (culling
//                  applied, no depth test), saturating at 255 — the value *is* the count;
//   overdraw-heat  the same counts in false colour, raw RGB, with a legend strip of
//                  heat_legend_height rows below the image: cell k (columns [k·W/L, (k+1)·W/L),
//                  L = heat_levels) is filled with overdraw_heat_color(k) and labelled k (the
//                  last cell "9+");
//   depth          grey per pixel for people: the nearest drawn depth mapped from the scene's
//                  nearest (255) to its farthest (64) drawn point, background 0 (llvmpipe_ref's
//                  convention); raw, not sRGB-encoded;
//   normals        rendered with the normals shader, (n + 1) / 2 written raw;
//   uv             rendered with UvViewShader: (u − ⌊u⌋, v − ⌊v⌋, 0) written raw; a mesh
//                  without uvs draws (0, 0, 0) and warns once (check_view_attributes);
//   barycentric    rendered with BarycentricViewShader: the perspective-correct barycentric
//                  coordinates (λ0, λ1, λ2) of the mesh triangle as raw RGB;
//   wireframe      the shaded picture (sRGB-encoded) with every set-up triangle's snapped edges
//                  drawn over it in wire_color, one pixel wide, no depth test (hidden edges of
//                  front faces show; culled faces do not);
//   tiles          the set-up triangles binned into 64×64 tiles exactly as the tiled rasterizer
//                  bins them (each triangle's pixel box), drawn as a heatmap: a tile's pixels
//                  are tiles_heat_color(count / max count), labelled with the count; raw RGB.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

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

// An RGB picture in [0, 1] per channel, row 0 at the top.
struct ViewImage {
    int width = 0, height = 0;
    std::vector<glm::vec3> pixels;
};

std::vector<std::uint8_t> overdraw_view(const Framebuffer& fb);

// From a resolved image's planar depth; values in [0, 1] for a raw 8-bit write.
std::vector<glm::vec3> depth_view(const Image& image);

// Overdraw heat: counts 0 … heat_levels − 2 each have their own colour, the last one stands
// for heat_levels − 1 and more.
inline constexpr int heat_levels = 10;
inline constexpr int heat_legend_height = 16;
glm::vec3 overdraw_heat_color(std::uint32_t count);
ViewImage overdraw_heat_view(const Framebuffer& fb); // fb.height() + heat_legend_height rows

// Warns once per object whose mesh lacks what `view` shows (uv without texture coordinates);
// under --strict that is an error. The view still draws (zeros).
void check_view_attributes(View view, const Scene& scene, const SceneAssets& assets,
                           Diagnostics& diagnostics);

// Clears `fb` and draws what `view` needs: the scene's materials, or the normals, uv or
// barycentric shader on every object. A sequence passes one renderer for all its frames.
void render_view(View view, const Scene& scene, const SceneAssets& assets,
                 const SceneRenderer& renderer, Framebuffer& fb, raster::DrawStats& stats);
void render_view(View view, const Scene& scene, const SceneAssets& assets,
                 const RenderSettings& settings, Framebuffer& fb, raster::DrawStats& stats);

// A projected triangle edge in window coordinates (x right, y down, pixel centres at +0.5),
// from the snapped vertices of a set-up triangle.
struct ScreenEdge {
    glm::vec2 a, b;
};
// Every edge of every triangle the rasterizers would draw for `scene` at width × height
// (clipped, culled and snapped as they do), three per triangle, in submission order.
std::vector<ScreenEdge> scene_edges(const Scene& scene, const SceneAssets& assets, int width,
                                    int height);

inline constexpr glm::vec3 wire_color{1.0f, 0.45f, 0.0f}; // linear orange
// Draws each edge one pixel wide over image.color: for n = ⌈max(|Δx|, |Δy|)⌉ steps, the pixel
// containing a + (b − a)·i/n, i = 0…n, so every drawn pixel's centre lies within √2/2 px of the
// edge. Edges are clipped to the image first.
void draw_wireframe(const std::vector<ScreenEdge>& edges, glm::vec3 color, Image& image);

// Set-up triangles per 64×64 tile (raster/detail/tile_grid.hpp, row-major), counted from each
// triangle's inclusive pixel box as raster/detail/tile_bins.hpp bins them.
std::vector<std::uint32_t> tile_triangle_counts(const Scene& scene, const SceneAssets& assets,
                                                int width, int height);
glm::vec3 tiles_heat_color(float t); // t in [0, 1]: black → blue → red → yellow → white
ViewImage tiles_view(const std::vector<std::uint32_t>& counts, int width, int height);

// Writes one frame of `view` (rendered by render_view into fb and resolved into image) to
// `output`: PNG for the raw views, the image's own format for shaded, normals, uv,
// barycentric and wireframe.
WriteSummary write_view(View view, const Scene& scene, const SceneAssets& assets,
                        const Framebuffer& fb, const Image& image,
                        const std::filesystem::path& output);

} // namespace brougham
