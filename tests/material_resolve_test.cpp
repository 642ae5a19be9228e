// Materials: the MTL's keys, overridden by the scene key by key; per-face material ranges drawn
// each with its own uniforms; vertex colours multiplying Kd; Ka times the scene's ambient; a
// texture shared by several materials and objects loaded once.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "brougham/assets/material.hpp"
#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/image/srgb.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "brougham/shading/surface.hpp"

namespace brougham {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("brougham_material_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& file, const std::string& text) {
    std::ofstream(file) << text;
}

// A 2×2 white 8-bit PNG (so textured colours equal Kd).
void write_white_png(const fs::path& file) {
    FloatImage image;
    image.width = 2;
    image.height = 2;
    image.channels = {"R", "G", "B"};
    image.values.assign(12, 1.0f);
    write_float_image(image, file);
}

MeshMaterial mtl_material() {
    MeshMaterial m;
    m.name = "shiny";
    m.diffuse = {0.5f, 0.25f, 0.125f};
    m.specular = {0.3f, 0.3f, 0.3f};
    m.ambient = {0.1f, 0.2f, 0.3f};
    m.shininess = 50.0f;
    m.dissolve = 0.75f;
    return m;
}

TEST(MaterialResolve, TakesEveryMtlKeyWhenTheSceneOverridesNone) {
    TextureCache cache;
    Diagnostics diagnostics;
    const MeshMaterial mtl = mtl_material();
    const ResolvedMaterial m = resolve_material(&mtl, {}, cache, diagnostics, {}, {});
    EXPECT_EQ(m.shading, "blinn-phong"); // Ks ≠ 0 and Ns > 0
    EXPECT_EQ(m.diffuse, mtl.diffuse);
    EXPECT_EQ(m.specular, mtl.specular);
    EXPECT_EQ(m.shininess, 50.0f);
    ASSERT_TRUE(m.ambient);
    EXPECT_EQ(*m.ambient, mtl.ambient);
    EXPECT_EQ(m.dissolve, 0.75f);
    EXPECT_EQ(m.color_texture, nullptr);
}

TEST(MaterialResolve, SceneOverridesKeyByKeyAndLeavesTheRest) {
    TextureCache cache;
    Diagnostics diagnostics;
    const MeshMaterial mtl = mtl_material();
    MaterialOverride only_color;
    only_color.color = glm::vec3(0.9f, 0.1f, 0.1f);
    const ResolvedMaterial a = resolve_material(&mtl, only_color, cache, diagnostics, {}, {});
    EXPECT_EQ(a.diffuse, glm::vec3(0.9f, 0.1f, 0.1f));
    EXPECT_EQ(a.specular, mtl.specular);
    EXPECT_EQ(a.shininess, 50.0f);
    EXPECT_EQ(a.shading, "blinn-phong");

    MaterialOverride shading_and_gloss;
    shading_and_gloss.shading = "lambert";
    shading_and_gloss.specular = glm::vec3(0.0f);
    shading_and_gloss.shininess = 7.0f;
    const ResolvedMaterial b =
        resolve_material(&mtl, shading_and_gloss, cache, diagnostics, {}, {});
    EXPECT_EQ(b.shading, "lambert");
    EXPECT_EQ(b.diffuse, mtl.diffuse);
    EXPECT_EQ(b.specular, glm::vec3(0.0f));
    EXPECT_EQ(b.shininess, 7.0f);
}

TEST(MaterialResolve, DefaultsWithoutMtlAndTheSceneTextureWinsOverMapKd) {
    const fs::path dir = temp_dir("defaults");
    write_white_png(dir / "scene.png");
    write_white_png(dir / "mtl.png");
    TextureCache cache;
    Diagnostics diagnostics;
    const ResolvedMaterial plain = resolve_material(nullptr, {}, cache, diagnostics, {}, {});
    EXPECT_EQ(plain.shading, "lambert");
    EXPECT_EQ(plain.diffuse, glm::vec3(0.8f));
    EXPECT_FALSE(plain.ambient); // the albedo reflects ambient light

    MaterialOverride textured;
    textured.texture = dir / "scene.png";
    const ResolvedMaterial t = resolve_material(nullptr, textured, cache, diagnostics, {}, {});
    EXPECT_EQ(t.diffuse, glm::vec3(1.0f)); // the texture as it is
    ASSERT_NE(t.color_texture, nullptr);

    MeshMaterial mtl = mtl_material();
    mtl.diffuse_texture = dir / "mtl.png";
    const ResolvedMaterial from_mtl = resolve_material(&mtl, {}, cache, diagnostics, {}, {});
    const ResolvedMaterial overridden =
        resolve_material(&mtl, textured, cache, diagnostics, {}, {});
    EXPECT_NE(from_mtl.color_texture, nullptr);
    EXPECT_EQ(overridden.color_texture, t.color_texture); // the scene's file, shared
    EXPECT_NE(overridden.color_texture, from_mtl.color_texture);
    EXPECT_EQ(cache.files_read(), 2);
    EXPECT_TRUE(diagnostics.warnings().empty());
}

TEST(MaterialResolve, MissingMapKdWarnsNamingTheFileAndDrawsTheCheckerOnWhite) {
    TextureCache cache;
    Diagnostics diagnostics;
    MeshMaterial mtl = mtl_material();
    mtl.diffuse = {0.1f, 0.1f, 0.1f};
    mtl.diffuse_texture = "/nonexistent/brougham/tex.png";
    const ResolvedMaterial m =
        resolve_material(&mtl, {}, cache, diagnostics, FileLoc{"model.obj"}, {});
    EXPECT_EQ(m.color_texture, cache.fallback());
    EXPECT_EQ(m.diffuse, glm::vec3(1.0f));
    ASSERT_EQ(diagnostics.warnings().size(), 1u);
    EXPECT_NE(diagnostics.warnings()[0].find("/nonexistent/brougham/tex.png"), std::string::npos);
    EXPECT_NE(diagnostics.warnings()[0].find("model.obj"), std::string::npos);
    Diagnostics strict(true);
    TextureCache strict_cache;
    EXPECT_THROW(resolve_material(&mtl, {}, strict_cache, strict, {}, {}), Error);
}

TEST(MaterialResolve, AnUndefinedUsemtlIsTheDefaultMaterialWithTheChecker) {
    TextureCache cache;
    Diagnostics diagnostics;
    MeshMaterial undefined;
    undefined.name = "nope";
    undefined.defined = false;
    const ResolvedMaterial m = resolve_material(&undefined, {}, cache, diagnostics, {}, {});
    EXPECT_EQ(m.name, "nope");
    EXPECT_EQ(m.shading, "lambert");
    EXPECT_EQ(m.color_texture, cache.fallback());
    EXPECT_EQ(m.diffuse, glm::vec3(1.0f)); // the checker as it is
    EXPECT_FALSE(m.ambient);
    EXPECT_TRUE(diagnostics.warnings().empty()); // (the loader reported it, with its line)

    // The scene's own texture wins over the checker, as over any map_Kd.
    const fs::path dir = temp_dir("undefined");
    write_white_png(dir / "scene.png");
    MaterialOverride textured;
    textured.texture = dir / "scene.png";
    const ResolvedMaterial t = resolve_material(&undefined, textured, cache, diagnostics, {}, {});
    ASSERT_NE(t.color_texture, nullptr);
    EXPECT_NE(t.color_texture, cache.fallback());
    EXPECT_EQ(t.diffuse, glm::vec3(1.0f));
}

TEST(MaterialResolve, WrapIsTheScenesElseMapKdsClampOptionElseRepeat) {
    TextureCache cache;
    Diagnostics diagnostics;
    MeshMaterial mtl = mtl_material();
    EXPECT_EQ(resolve_material(&mtl, {}, cache, diagnostics, {}, {}).wrap, WrapMode::repeat);
    EXPECT_EQ(resolve_material(nullptr, {}, cache, diagnostics, {}, {}).wrap, WrapMode::repeat);
    mtl.diffuse_wrap = WrapMode::clamp;
    const ResolvedMaterial clamped = resolve_material(&mtl, {}, cache, diagnostics, {}, {});
    EXPECT_EQ(clamped.wrap, WrapMode::clamp);
    EXPECT_EQ(surface_maps(clamped).wrap, WrapMode::clamp);
    MaterialOverride repeat;
    repeat.wrap = WrapMode::repeat;
    EXPECT_EQ(resolve_material(&mtl, repeat, cache, diagnostics, {}, {}).wrap, WrapMode::repeat);
    MaterialOverride clamp;
    clamp.wrap = WrapMode::clamp;
    EXPECT_EQ(resolve_material(nullptr, clamp, cache, diagnostics, {}, {}).wrap, WrapMode::clamp);
}

// Two quads side by side in one OBJ, each half with its own material (sharing one texture),
// one drawn with vertex colours; unlit and lit through the whole scene path.
struct RenderedScene {
    Framebuffer fb{1, 1, 1};
    std::vector<std::string> warnings;
    int texture_files = 0;
};

RenderedScene render(const fs::path& dir, const std::string& scene_text) {
    Diagnostics diagnostics;
    const Scene scene = parse_scene_text(scene_text, dir / "scene.toml", diagnostics);
    MeshCache meshes;
    const SceneAssets assets = load_scene_assets(scene, meshes, diagnostics);
    RenderedScene out;
    out.fb = make_framebuffer(scene);
    raster::DrawStats stats;
    RenderSettings settings;
    settings.rasterizer = RasterizerKind::reference;
    render_scene(scene, assets, settings, out.fb, stats);
    Framebuffer tiled = make_framebuffer(scene);
    settings.rasterizer = RasterizerKind::tiled;
    settings.threads = 2;
    render_scene(scene, assets, settings, tiled, stats);
    EXPECT_EQ(tiled.colors(), out.fb.colors());
    out.warnings = diagnostics.warnings();
    return out;
}

const char* two_quads_obj = R"(mtllib two.mtl
v -1 -1 0 1 0.5 0.25
v 0 -1 0 1 0.5 0.25
v 0 1 0 1 0.5 0.25
v -1 1 0 1 0.5 0.25
v 0 -1 0 1 1 1
v 1 -1 0 1 1 1
v 1 1 0 1 1 1
v 0 1 0 1 1 1
vt 0 0
vn 0 0 1
usemtl left
f 1/1/1 2/1/1 3/1/1 4/1/1
usemtl right
f 5/1/1 6/1/1 7/1/1 8/1/1
)";
const char* two_mtl = R"(newmtl left
Kd 0.5 0.5 0.5
Ka 0.2 0.4 0.6
map_Kd white.png
newmtl right
Kd 0.25 0.75 1.0
Ka 0.5 0.5 0.5
map_Kd white.png
)";

std::string scene_with(const std::string& material, const std::string& lights) {
    return "[image]\nwidth = 32\nheight = 16\n[camera]\nposition = [0, 0, 5]\nlook_at = [0, 0, "
           "0]\nprojection = \"orthographic\"\northo_height = 2.0\n" +
           lights + "[[object]]\nmesh = \"two.obj\"\n" + material;
}

glm::vec3 pixel(const Framebuffer& fb, int x, int y) {
    return glm::vec3(fb.colors()[fb.pixel_index(x, y)]);
}

TEST(MaterialRanges, EachRangeDrawsWithItsOwnMaterialAndVertexColoursMultiplyKd) {
    const fs::path dir = temp_dir("ranges");
    write(dir / "two.obj", two_quads_obj);
    write(dir / "two.mtl", two_mtl);
    write_white_png(dir / "white.png");
    const RenderedScene r = render(dir, scene_with("material = { shading = \"unlit\" }\n", ""));
    EXPECT_TRUE(r.warnings.empty());
    // Left half: Kd (0.5) × vertex colour (1, 0.5, 0.25); right half: Kd × white.
    EXPECT_EQ(pixel(r.fb, 10, 8), glm::vec3(0.5f, 0.25f, 0.125f));
    EXPECT_EQ(pixel(r.fb, 21, 8), glm::vec3(0.25f, 0.75f, 1.0f));
}

TEST(MaterialRanges, KaReflectsTheScenesAmbientLight) {
    const fs::path dir = temp_dir("ambient");
    write(dir / "two.obj", two_quads_obj);
    write(dir / "two.mtl", two_mtl);
    write_white_png(dir / "white.png");
    const RenderedScene r =
        render(dir, scene_with("material = { shading = \"lambert\" }\n",
                               "[[light]]\ntype = \"ambient\"\ncolor = [1.0, 0.5, 1.0]\n"
                               "intensity = 0.5\n"));
    // Ka × vertex colour × texture (white) × ambient (0.5, 0.25, 0.5).
    const glm::vec3 left = pixel(r.fb, 10, 8), right = pixel(r.fb, 21, 8);
    EXPECT_FLOAT_EQ(left.r, 0.2f * 1.0f * 0.5f);
    EXPECT_FLOAT_EQ(left.g, 0.4f * 0.5f * 0.25f);
    EXPECT_FLOAT_EQ(left.b, 0.6f * 0.25f * 0.5f);
    EXPECT_FLOAT_EQ(right.r, 0.5f * 0.5f);
    EXPECT_FLOAT_EQ(right.g, 0.5f * 0.25f);
}

TEST(MaterialRanges, ATextureSharedByMaterialsAndObjectsIsLoadedOnce) {
    const fs::path dir = temp_dir("shared");
    write(dir / "two.obj", two_quads_obj);
    write(dir / "two.mtl", two_mtl);
    write_white_png(dir / "white.png");
    Diagnostics diagnostics;
    const Scene scene =
        parse_scene_text(scene_with("", "") + "[[object]]\nmesh = \"two.obj\"\nnormals = \"flat\"\n"
                                              "material = { texture = \"white.png\" }\n",
                         dir / "scene.toml", diagnostics);
    MeshCache meshes;
    const SceneAssets assets = load_scene_assets(scene, meshes, diagnostics);
    const Texture* t = assets.objects[0].materials.by_index[0].color_texture.get();
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(assets.objects[0].materials.by_index[1].color_texture.get(), t);
    EXPECT_EQ(assets.objects[1].materials.by_index[0].color_texture.get(), t);
    EXPECT_EQ(assets.objects[1].materials.by_index[1].color_texture.get(), t);
}

TEST(MaterialRanges, UnknownUsemtlAndMissingMtlWarnNamingTheObj) {
    const fs::path dir = temp_dir("unknown");
    write(dir / "two.obj", std::string(two_quads_obj) + "usemtl nowhere\nf 1 2 3\n");
    write(dir / "two.mtl", two_mtl);
    write_white_png(dir / "white.png");
    const RenderedScene r = render(dir, scene_with("", ""));
    bool named = false;
    for (const std::string& w : r.warnings)
        named = named ||
                (w.find("two.obj") != std::string::npos && w.find("nowhere") != std::string::npos);
    EXPECT_TRUE(named);

    write(dir / "two.obj", std::string("mtllib absent.mtl\n") + (two_quads_obj + 15));
    const RenderedScene missing = render(dir, scene_with("", ""));
    bool mtl_named = false;
    for (const std::string& w : missing.warnings)
        mtl_named = mtl_named || w.find("absent.mtl") != std::string::npos;
    EXPECT_TRUE(mtl_named);
}

// One quad over the whole 32×16 image (unlit), its left half naming no material and its right
// half `usemtl nope`, which no MTL defines; uv (0, 0)–(1, 1) over each half.
const char* const undefined_usemtl_obj = R"(mtllib two.mtl
v -2 -1 0
v 0 -1 0
v 0 1 0
v -2 1 0
v 2 -1 0
v 2 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 2/2 3/3 4/4
usemtl nope
f 2/1 5/2 6/3 3/4
)";

std::string unlit_scene(const std::string& material) {
    return "[image]\nwidth = 32\nheight = 16\n[camera]\nposition = [0, 0, 5]\nlook_at = [0, 0, "
           "0]\nprojection = \"orthographic\"\northo_height = 2.0\n[[object]]\nmesh = \"two.obj\"\n"
           "material = { shading = \"unlit\"" +
           material + " }\n";
}

TEST(MaterialRanges, FacesOfAnUndefinedUsemtlShowTheCheckerAndTheOthersTheirMaterial) {
    const fs::path dir = temp_dir("undefined_usemtl");
    write(dir / "two.obj", undefined_usemtl_obj);
    write(dir / "two.mtl", two_mtl);
    write_white_png(dir / "white.png");
    const RenderedScene r = render(dir, unlit_scene(""));
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], (dir / "two.obj").string() +
                                 ":13: usemtl 'nope': no such material in two.mtl; its faces are "
                                 "drawn as a magenta/black checker");
    int magenta = 0, black = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) {
            const glm::vec3 p = pixel(r.fb, x, y);
            if (x < 16) {
                EXPECT_EQ(p, glm::vec3(0.8f)) << x << ", " << y; // the default grey
                continue;
            }
            magenta += p == glm::vec3(1, 0, 1);
            black += p == glm::vec3(0, 0, 0);
        }
    EXPECT_GT(magenta, 32);
    EXPECT_GT(black, 32);

    // --strict: loading the scene's assets fails, naming the OBJ's line and the object.
    Diagnostics strict(true);
    const Scene scene = parse_scene_text(unlit_scene(""), dir / "scene.toml", strict);
    MeshCache meshes;
    try {
        load_scene_assets(scene, meshes, strict);
        ADD_FAILURE() << "no error under --strict";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir / "two.obj").string() +
                      ":13: usemtl 'nope': no such material in two.mtl (an error under --strict)"
                      "; named by object.0.mesh at " +
                      (dir / "scene.toml").string() + ":10:8");
    }
}

// A quad over the whole 32×16 image with u from −1 to 2 (v from 0 to 1), textured with an 8×1
// strip: texels 0–3 red, 4–7 green. Drawn at level 0 (ρ = 8 · 3/32 < 1).
const char* const wide_uv_obj = R"(mtllib strip.mtl
v -2 -1 0
v 2 -1 0
v 2 1 0
v -2 1 0
vt -1 0
vt 2 0
vt 2 1
vt -1 1
usemtl strip
f 1/1 2/2 3/3 4/4
)";

void write_strip_png(const fs::path& file) {
    FloatImage image;
    image.width = 8;
    image.height = 1;
    image.channels = {"R", "G", "B"};
    for (int x = 0; x < 8; ++x)
        for (float v : {x < 4 ? 1.0f : 0.0f, x < 4 ? 0.0f : 1.0f, 0.0f}) image.values.push_back(v);
    write_float_image(image, file);
}

TEST(MaterialRanges, WrapModesDifferOutsideZeroToOneAsExpected) {
    const fs::path dir = temp_dir("wrap");
    write(dir / "two.obj", wide_uv_obj);
    write_strip_png(dir / "strip.png");
    const glm::vec3 red{1, 0, 0}, green{0, 1, 0};
    // Pixel 7: u = −1 + 3 · 7.5/32 ≈ −0.30; pixel 24: u ≈ 1.30; pixel 16: u ≈ 0.55 (inside).
    auto expect = [&](const std::string& mtl, const std::string& scene_wrap, WrapMode wrap) {
        write(dir / "strip.mtl", mtl);
        const RenderedScene r = render(dir, unlit_scene(scene_wrap)); // (checks tiled == ref)
        EXPECT_TRUE(r.warnings.empty());
        const bool repeat = wrap == WrapMode::repeat;
        for (int y = 0; y < 16; ++y) {
            // repeat: u − ⌊u⌋ ≈ 0.70 (green), 0.30 (red); clamp: the edge texels.
            EXPECT_EQ(pixel(r.fb, 7, y), repeat ? green : red) << mtl << scene_wrap << y;
            EXPECT_EQ(pixel(r.fb, 24, y), repeat ? red : green) << mtl << scene_wrap << y;
        }
        return pixel(r.fb, 16, 8);
    };
    const glm::vec3 inside_repeat =
        expect("newmtl strip\nKd 1 1 1\nmap_Kd strip.png\n", "", WrapMode::repeat);
    const glm::vec3 inside_clamp =
        expect("newmtl strip\nKd 1 1 1\nmap_Kd -clamp on strip.png\n", "", WrapMode::clamp);
    EXPECT_EQ(inside_repeat, inside_clamp); // inside [0, 1] the modes agree
    // The scene's key overrides the MTL's option, either way.
    expect("newmtl strip\nKd 1 1 1\nmap_Kd -clamp on strip.png\n", ", wrap = \"repeat\"",
           WrapMode::repeat);
    expect("newmtl strip\nKd 1 1 1\nmap_Kd strip.png\n", ", wrap = \"clamp\"", WrapMode::clamp);
}

} // namespace
} // namespace brougham
