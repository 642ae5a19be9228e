#pragma once
// What the raster tests share: exact window placement, drawing through any rasterizer, an
// independent coverage oracle, and reports that list offending samples as MISSING /
// OVERLAPPING / WRONG DATA with their coordinates (after Scotty3D's rasterizer tests).
//
// Every test is typed over `RasterizerTypes`, so each case runs on every rasterizer in that
// list (they share draw(mesh, shader, settings, fb, stats)); a new one is one more entry.
//
// Window space is the contract's (docs/design.md §4): x right, y down, pixel (i, j) covers
// [i, i+1) × [j, j+1) and its sample is the centre (i + 0.5, j + 0.5).

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include "brougham/assets/mesh.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"

namespace brougham::raster_test {

// The rasterizers every Raster* test runs on: the reference (the oracle) and the tiled one,
// which must draw the same.
using RasterizerTypes = ::testing::Types<raster::ReferenceRasterizer, raster::TiledRasterizer>;

// ---- Drawing ------------------------------------------------------------------------------

// Positions only; the clip position is clip_from_object · position. Writes opaque white, with
// the red channel 1 for front faces and 0 for back faces.
struct CoverageShader {
    struct Varyings {};
    glm::mat4 clip_from_object{1.0f};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        return {f.front_facing ? 1.0f : 0.0f, 1.0f, 1.0f, 1.0f};
    }
};

// One draw through `Rasterizer` into an existing framebuffer.
template <class Rasterizer, class S>
void draw_into(Framebuffer& fb, const Mesh& mesh, const S& shader,
               const raster::DrawSettings& settings, raster::DrawStats& stats) {
    Rasterizer{}.draw(mesh, shader, settings, fb, stats);
}

struct DrawResult {
    Framebuffer framebuffer;
    raster::DrawStats stats;
};

// One draw through `Rasterizer` into a fresh width × height, 1-sample framebuffer.
template <class Rasterizer, class S>
DrawResult draw_fresh(int width, int height, const Mesh& mesh, const S& shader,
                      const raster::DrawSettings& settings) {
    DrawResult r{Framebuffer(width, height, 1), {}};
    draw_into<Rasterizer>(r.framebuffer, mesh, shader, settings, r.stats);
    return r;
}

// Culling off: what the fill-rule and watertightness tests draw with.
inline raster::DrawSettings no_culling(std::uint32_t object_id = 1) {
    raster::DrawSettings s;
    s.cull = raster::FaceCull::none;
    s.object_id = object_id;
    return s;
}

// ---- Exact window placement ---------------------------------------------------------------

// A window-space triangle (pixels, y down), in submission order.
using WindowTriangle = std::array<glm::dvec2, 3>;

// The NDC position of a window position on a width × height viewport:
//   x_ndc = (x − W/2) / (W/2), y_ndc = (H/2 − y) / (H/2).
// With W/2 and H/2 powers of two and x, y on the 1/256 grid, this and the rasterizer's viewport
// transform are exact in float, so the vertex snaps to exactly (x, y).
glm::vec3 ndc_from_window(glm::dvec2 window, int width, int height, float z_ndc = 0.0f);

// A mesh of window-space triangles drawn with an identity clip_from_object (w = 1).
Mesh window_mesh(const std::vector<WindowTriangle>& triangles, int width, int height);

// Draws window triangle i as its own draw with object id first_id + i, culling off, into fb.
template <class Rasterizer>
raster::DrawStats draw_window_triangles(Framebuffer& fb,
                                        const std::vector<WindowTriangle>& triangles,
                                        std::uint32_t first_id = 1) {
    raster::DrawStats stats;
    for (std::size_t i = 0; i < triangles.size(); ++i)
        draw_into<Rasterizer>(fb, window_mesh({triangles[i]}, fb.width(), fb.height()),
                              CoverageShader{}, no_culling(first_id + std::uint32_t(i)), stats);
    return stats;
}

// Any triangle list as a mesh (three fresh vertices per triangle).
Mesh triangle_mesh(const std::vector<std::array<glm::vec3, 3>>& triangles);

// The 8 symmetries of the square viewport (side `size`) applied to a window position: 4
// rotations by 90° about the centre, each optionally mirrored in x. Sample centres map to
// sample centres.
glm::dvec2 square_symmetry(int symmetry, glm::dvec2 p, int size);

// ---- Expected maps ------------------------------------------------------------------------

// A per-pixel count (expected overdraw), row 0 at the top.
struct CountMap {
    int width = 0, height = 0;
    std::vector<int> counts;

    CountMap(int w, int h)
        : width(w)
        , height(h)
        , counts(std::size_t(w) * std::size_t(h), 0) {}
    int& at(int x, int y) { return counts[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    int at(int x, int y) const {
        return counts[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
    CountMap& operator+=(const CountMap& o);
    int max() const;
};

// The independent coverage oracle: whether the triangle covers the window sample (sx, sy),
// in double with an explicitly geometric top-left classification, written without the
// rasterizer's code. Vertices are first snapped to the 1/256 grid (round half to even, like
// llrint); inputs meant to be exact should already be on it. Zero area covers nothing.
//   Inside an edge: the sample is strictly on the same side as the third vertex, or exactly on
//   the edge line and the edge is top (horizontal, third vertex below it, y down) or left
//   (not horizontal, third vertex to its right).
bool oracle_covers(const WindowTriangle& triangle, double sx, double sy);

// The oracle's overdraw of a list of triangles at every pixel centre.
CountMap oracle_overdraw(const std::vector<WindowTriangle>& triangles, int width, int height);

// ---- Reports ------------------------------------------------------------------------------

// Collects offending samples and turns them into a gtest assertion result listing them.
class RasterReport {
public:
    explicit RasterReport(std::string what)
        : what_(std::move(what)) {}

    void missing(int x, int y, const std::string& detail = {});
    void overlapping(int x, int y, const std::string& detail = {});
    void wrong_data(int x, int y, const std::string& detail = {});
    void note(std::string text) { notes_ += text + "\n"; }
    bool ok() const { return missing_.empty() && overlapping_.empty() && wrong_.empty(); }

    // Success, or a failure that lists (up to a limit) every offending sample by kind.
    ::testing::AssertionResult result() const;

private:
    std::string what_, notes_;
    std::vector<std::string> missing_, overlapping_, wrong_;
};

// Overdraw equals `expected` at every pixel: fewer fragments are MISSING, more are
// OVERLAPPING (a sample hit twice, or hit where nothing was expected).
::testing::AssertionResult overdraw_matches(const CountMap& expected, const Framebuffer& fb);

// A hand-drawn expectation, one string per row from the top: '.' nothing drawn, a digit d
// exactly one fragment, from the draw with object id d (a wrong id is WRONG DATA).
::testing::AssertionResult coverage_matches(const std::vector<std::string>& picture,
                                            const Framebuffer& fb);

// The overdraw map as text ('.' for 0, digits, '#' above 9), for messages.
std::string overdraw_picture(const Framebuffer& fb);

// ---- Seeded randomness, identical on every standard library -------------------------------

// std::mt19937's sequence is specified by the standard; the distributions are not, so the
// tests draw from it directly.
class SeededRandom {
public:
    explicit SeededRandom(std::uint32_t seed)
        : engine_(seed) {}
    double uniform() { return double(engine_()) / 4294967296.0; } // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    int integer(int lo, int hi) { return lo + int(engine_() % std::uint32_t(hi - lo + 1)); }
    bool coin() { return (engine_() & 1u) != 0; }

private:
    std::mt19937 engine_;
};

} // namespace brougham::raster_test
