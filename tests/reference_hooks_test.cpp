// The course's hooks into the reference rasterizer's path (raster/reference_hooks.hpp,
// ReferenceHooks in render/scene_renderer.hpp): with brougham's own functions in them the
// hooked path draws what the unhooked one does — the same bits for coverage and rotation,
// within rounding for interpolation — and a wrong function shows, so the hooks are really
// where the exercises say. The tiled rasterizer refuses them.

#include "brougham/raster/reference_hooks.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/raster/edge_function.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"

namespace brougham {
namespace {

using raster::FixedPoint2;

// brougham's own functions, as the exercises' solution builds pass them.
std::int64_t own_edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    return raster::EdgeFunction::from(a, b).at(p.x, p.y);
}
bool own_is_top_left(FixedPoint2 a, FixedPoint2 b) {
    return raster::EdgeFunction::from(a, b).bias == 0;
}
glm::mat3 own_rotation(const Quaternion& q) {
    return q.to_mat3();
}
// Wrong ones, each a classic mistake.
bool every_edge_owns(FixedPoint2, FixedPoint2) {
    return true; // `E >= 0` everywhere: shared edges drawn twice
}
glm::mat3 transposed_rotation(const Quaternion& q) {
    return glm::transpose(q.to_mat3()); // the inverse rotation
}
float affine(const std::array<float, 3>& weights, const std::array<float, 3>&,
             const std::array<float, 3>& values) {
    return weights[0] * values[0] + weights[1] * values[1] + weights[2] * values[2];
}

struct Loaded {
    Scene scene;
    MeshCache cache;
    SceneAssets assets;
    explicit Loaded(const std::string& stem, std::vector<std::string> overrides = {}) {
        Diagnostics diagnostics;
        overrides.push_back("image.width=160");
        overrides.push_back("image.height=90");
        scene = parse_scene_file(std::string(BROUGHAM_SOURCE_DIR "/scenes/") + stem + ".toml",
                                 diagnostics, overrides);
        assets = load_scene_assets(scene, cache, diagnostics);
    }
};

Framebuffer render(const Loaded& loaded, const ReferenceHooks& hooks, int samples = 1) {
    RenderSettings settings;
    settings.rasterizer = RasterizerKind::reference;
    settings.reference_hooks = hooks;
    Scene scene = loaded.scene;
    scene.image.samples = samples;
    Framebuffer fb = make_framebuffer(scene);
    raster::DrawStats stats;
    SceneRenderer(settings).render(scene, loaded.assets, fb, stats);
    return fb;
}

bool same_bits(const Framebuffer& a, const Framebuffer& b) {
    return std::memcmp(a.colors().data(), b.colors().data(),
                       a.colors().size() * sizeof(glm::vec4)) == 0 &&
           a.depths() == b.depths() && a.overdraw() == b.overdraw();
}

float largest_difference(const Framebuffer& a, const Framebuffer& b) {
    float worst = 0;
    for (std::size_t i = 0; i < a.colors().size(); ++i)
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::fabs(a.colors()[i][c] - b.colors()[i][c]));
    return worst;
}

ReferenceHooks coverage_hooks(bool (*top_left)(FixedPoint2, FixedPoint2)) {
    ReferenceHooks hooks;
    hooks.raster.edge_function = own_edge_function;
    hooks.raster.is_top_left = top_left;
    return hooks;
}

TEST(ReferenceHooks, OwnCoverageFunctionsGiveTheSameBitsAt1xAnd4x) {
    const Loaded showcase("showcase");
    for (const int samples : {1, 4})
        EXPECT_TRUE(same_bits(render(showcase, coverage_hooks(own_is_top_left), samples),
                              render(showcase, {}, samples)))
            << samples << " samples";
}

// Positions only, white.
struct WhiteShader {
    struct Varyings {};
    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {glm::vec4(in.position, 1.0f), {}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>&) const { return {1, 1, 1, 1}; }
};

TEST(ReferenceHooks, AFillRuleThatOwnsEveryEdgeDrawsSharedEdgesTwice) {
    // The quad over the whole 64 × 64 viewport, split along the diagonal from (0, 64) to
    // (64, 0), which runs through the centres of the 64 pixels with x + y = 63.
    Mesh quad;
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    const auto overdraw = [&](const raster::ReferenceRasterHooks& hooks) {
        Framebuffer fb(64, 64, 1);
        raster::DrawStats stats;
        raster::ReferenceRasterizer(hooks).draw(quad, WhiteShader{}, {}, fb, stats);
        return fb.overdraw();
    };
    raster::ReferenceRasterHooks own, wrong;
    own.edge_function = wrong.edge_function = own_edge_function;
    own.is_top_left = own_is_top_left;
    wrong.is_top_left = every_edge_owns;
    EXPECT_EQ(overdraw(own), std::vector<std::uint32_t>(64 * 64, 1));
    const std::vector<std::uint32_t> twice = overdraw(wrong);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            ASSERT_EQ(twice[std::size_t(y * 64 + x)], x + y == 63 ? 2u : 1u) << x << ", " << y;
}

TEST(ReferenceHooks, OwnRotationGivesTheSameBitsAndATransposedOneTurnsTheOtherWay) {
    const Loaded showcase("showcase"); // its objects turn about axes with x components
    ReferenceHooks own, transposed;
    own.rotation_matrix = own_rotation;
    transposed.rotation_matrix = transposed_rotation;
    const Framebuffer plain = render(showcase, {});
    EXPECT_TRUE(same_bits(render(showcase, own), plain));
    EXPECT_GT(largest_difference(render(showcase, transposed), plain), 0.1f);
}

TEST(ReferenceHooks, TheTextbookInterpolationIsThePlanesWithinRoundingAndAffineIsNot) {
    // The checker floor at a grazing angle, unlit and textured: uv decides every pixel.
    const Loaded floor("mipmap_checker");
    ReferenceHooks textbook, wrong;
    textbook.raster.perspective_correct = raster::interpolate_perspective;
    wrong.raster.perspective_correct = affine;
    const Framebuffer plain = render(floor, {});
    const Framebuffer hooked = render(floor, textbook);
    // Depth and coverage are the planes' either way; only the varyings come from the hook.
    EXPECT_EQ(hooked.depths(), plain.depths());
    EXPECT_EQ(hooked.overdraw(), plain.overdraw());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < plain.colors().size(); ++i)
        differing += std::fabs(plain.colors()[i].r - hooked.colors()[i].r) > 1.0f / 255;
    EXPECT_LE(differing, plain.colors().size() / 1000); // rounding at a few checker edges
    const Framebuffer affine_floor = render(floor, wrong);
    std::size_t wrong_pixels = 0;
    for (std::size_t i = 0; i < plain.colors().size(); ++i)
        wrong_pixels += std::fabs(plain.colors()[i].r - affine_floor.colors()[i].r) > 0.1f;
    EXPECT_GT(wrong_pixels, plain.colors().size() / 10); // the checks bend along the diagonal
}

// The textbook form at random points of random triangles, against the planes' answer in
// double: a few float roundings apart.
TEST(ReferenceHooks, InterpolatePerspectiveIsValueOverWOverOneOverW) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> weight(0.0f, 1.0f), w(0.1f, 50.0f), value(-10, 10);
    for (int i = 0; i < 10000; ++i) {
        std::array<float, 3> l{weight(random), weight(random), 0};
        if (l[0] + l[1] > 1) l = {1 - l[0], 1 - l[1], 0};
        l[2] = 1 - l[0] - l[1];
        const std::array<float, 3> ws{w(random), w(random), w(random)};
        const std::array<float, 3> vs{value(random), value(random), value(random)};
        double num = 0, den = 0;
        for (int k = 0; k < 3; ++k) {
            num += double(l[k]) * vs[k] / ws[k];
            den += double(l[k]) / ws[k];
        }
        EXPECT_NEAR(raster::interpolate_perspective(l, ws, vs), num / den, 1e-4) << i;
    }
    // Equal w: perspective-correct is affine.
    EXPECT_FLOAT_EQ(raster::interpolate_perspective({0.25f, 0.25f, 0.5f}, {3, 3, 3}, {4, 8, 0}),
                    3.0f);
}

TEST(ReferenceHooks, TheTiledRasterizerAndAHalfSetCoverageHookAreRefused) {
    RenderSettings tiled;
    tiled.reference_hooks.rotation_matrix = own_rotation;
    EXPECT_THROW(SceneRenderer{tiled}, std::invalid_argument);
    RenderSettings half;
    half.rasterizer = RasterizerKind::reference;
    half.reference_hooks.raster.edge_function = own_edge_function;
    EXPECT_THROW(SceneRenderer{half}, std::invalid_argument);
}

} // namespace
} // namespace brougham
