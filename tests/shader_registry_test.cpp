// Shaders by name (render/shader_registry.hpp, assets/shader_schema.hpp): a shader added to a
// registry outside the library is drawn from a scene that names it, with the parameters the
// material gives, on both rasterizers, to the bits of drawing it by hand; the erased call is
// made once per material-range draw; the parser checks names and parameters with located
// messages; a registry refuses what it cannot hold.

#include "brougham/render/shader_registry.hpp"

#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "../examples/custom_shader/toon_shader.hpp"
#include "brougham/assets/mesh_cache.hpp"
#include "brougham/math/transform.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"

namespace brougham {
namespace {

const std::string sphere = BROUGHAM_SOURCE_DIR "/scenes/meshes/uv_sphere.obj";

// A lit sphere whose material is `material` (TOML inline-table contents).
std::string sphere_scene(const std::string& material) {
    return "[image]\nwidth = 96\nheight = 64\nbackground = [0.1, 0.1, 0.2]\n"
           "[camera]\nposition = [0.4, 0.6, 3.0]\nlook_at = [0, 0, 0]\n"
           "[[light]]\ntype = \"directional\"\ndirection = [-0.5, -1.0, -0.6]\n"
           "[[object]]\nmesh = \"" +
           sphere + "\"\nmaterial = { " + material + " }\n";
}

ShaderRegistry with_toon() {
    ShaderRegistry shaders;
    shaders.add<ToonShader>("toon", ToonShader::schema());
    return shaders;
}

bool same_bits(const Framebuffer& a, const Framebuffer& b) {
    return a.colors().size() == b.colors().size() &&
           std::memcmp(a.colors().data(), b.colors().data(),
                       a.colors().size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.depths().data(), b.depths().data(), a.depths().size() * sizeof(float)) ==
               0 &&
           a.object_ids() == b.object_ids();
}

struct Loaded {
    Scene scene;
    MeshCache cache;
    SceneAssets assets;
};

std::unique_ptr<Loaded> load(const std::string& text, const ShaderCatalog& catalog,
                             const std::vector<std::string>& overrides = {}) {
    auto loaded = std::make_unique<Loaded>();
    Diagnostics diagnostics;
    loaded->scene = parse_scene_text(text, "scene.toml", diagnostics, overrides, catalog);
    loaded->assets = load_scene_assets(loaded->scene, loaded->cache, diagnostics);
    return loaded;
}

Framebuffer render(const Loaded& loaded, const ShaderRegistry& shaders, RasterizerKind kind) {
    RenderSettings settings;
    settings.rasterizer = kind;
    settings.threads = 2;
    Framebuffer fb = make_framebuffer(loaded.scene);
    raster::DrawStats stats;
    SceneRenderer(settings, shaders).render(loaded.scene, loaded.assets, fb, stats);
    return fb;
}

// The toon sphere drawn by hand: the uniforms SceneRenderer gives the shader, on the
// reference rasterizer.
Framebuffer toon_by_hand(const Loaded& loaded, int bands, float rim) {
    const SceneObject& object = loaded.scene.objects[0];
    const ObjectAssets& assets = loaded.assets.objects[0];
    Framebuffer fb = make_framebuffer(loaded.scene);
    fb.clear(glm::vec4(loaded.scene.image.background, 1.0f));
    ToonShader shader;
    shader.world_from_object = world_from_object_of(object, assets);
    shader.clip_from_object =
        loaded.scene.camera.clip_from_world(float(fb.width()) / float(fb.height())) *
        shader.world_from_object;
    shader.normal_matrix = normal_matrix_of(shader.world_from_object);
    shader.camera_position = loaded.scene.camera.position;
    shader.to_light = -glm::normalize(loaded.scene.lights[0].direction);
    shader.color = assets.materials.fallback.diffuse;
    shader.bands = bands;
    shader.rim = rim;
    raster::DrawStats stats;
    raster::ReferenceRasterizer{}.draw(
        *assets.mesh, shader, draw_settings_of(object, shader.world_from_object, 0), fb, stats);
    return fb;
}

TEST(ShaderRegistry, BuiltInNamesAreTheBuiltInCatalogs) {
    const ShaderRegistry shaders;
    EXPECT_EQ(shaders.catalog().names(), builtin_shader_catalog().names());
    EXPECT_EQ(shaders.catalog().names(),
              (std::vector<std::string_view>{"unlit", "lambert", "blinn-phong", "blinn_phong",
                                             "normals"}));
    for (const std::string_view name : shaders.catalog().names())
        EXPECT_NE(shaders.find(name), nullptr) << name;
    EXPECT_EQ(shaders.find("blinn_phong"), shaders.find("blinn-phong"));
    EXPECT_EQ(shaders.find("toon"), nullptr);
}

TEST(ShaderRegistry, AScenesToonMaterialDrawsTheToonShaderWithItsParametersOnBothRasterizers) {
    const ShaderRegistry shaders = with_toon();
    const auto loaded =
        load(sphere_scene("shading = \"toon\", bands = 4, rim = 0.1, color = [0.2, 0.7, 0.3]"),
             shaders.catalog());
    const ResolvedMaterial& material = loaded->assets.objects[0].materials.fallback;
    EXPECT_EQ(material.shading, "toon");
    ASSERT_EQ(material.parameters.count("bands"), 1u);
    EXPECT_EQ(std::get<int>(material.parameters.at("bands")), 4);

    const Framebuffer expected = toon_by_hand(*loaded, 4, 0.1f);
    EXPECT_TRUE(same_bits(render(*loaded, shaders, RasterizerKind::reference), expected));
    EXPECT_TRUE(same_bits(render(*loaded, shaders, RasterizerKind::tiled), expected));
    // The parameters matter: 3 bands is another picture.
    EXPECT_FALSE(same_bits(expected, toon_by_hand(*loaded, 3, 0.1f)));
}

TEST(ShaderRegistry, AParameterTheMaterialLeavesOutIsTheSchemasDefault) {
    const ShaderRegistry shaders = with_toon();
    const auto loaded = load(sphere_scene("shading = \"toon\""), shaders.catalog());
    EXPECT_TRUE(loaded->assets.objects[0].materials.fallback.parameters.empty());
    EXPECT_TRUE(same_bits(render(*loaded, shaders, RasterizerKind::reference),
                          toon_by_hand(*loaded, 3, 0.25f)));
}

TEST(ShaderRegistry, SetOverridesAParameterAndTheShaderName) {
    const ShaderRegistry shaders = with_toon();
    const auto loaded = load(sphere_scene("shading = \"lambert\""), shaders.catalog(),
                             {"object.0.material.shading=\"toon\"", "object.0.material.bands=5"});
    const ResolvedMaterial& material = loaded->assets.objects[0].materials.fallback;
    EXPECT_EQ(material.shading, "toon");
    EXPECT_EQ(std::get<int>(material.parameters.at("bands")), 5);
    EXPECT_TRUE(same_bits(render(*loaded, shaders, RasterizerKind::tiled),
                          toon_by_hand(*loaded, 5, 0.25f)));
}

TEST(ShaderRegistry, AFactoryIsCalledOncePerMaterialRangeDrawNeverPerFragment) {
    auto calls = std::make_shared<int>(0);
    ShaderRegistry shaders;
    shaders.add("counted", ToonShader::schema(), [calls](const ShaderInputs& in) {
        ++*calls;
        return ToonShader::from(in);
    });
    // Two objects, one material range each.
    const auto loaded =
        load(sphere_scene("shading = \"counted\"") + "[[object]]\nmesh = \"" + sphere +
                 "\"\nposition = [1, 0, -1]\nmaterial = { shading = \"counted\" }\n",
             shaders.catalog());
    for (const RasterizerKind kind : {RasterizerKind::reference, RasterizerKind::tiled}) {
        *calls = 0;
        RenderSettings settings;
        settings.rasterizer = kind;
        Framebuffer fb = make_framebuffer(loaded->scene);
        raster::DrawStats stats;
        SceneRenderer(settings, shaders).render(loaded->scene, loaded->assets, fb, stats);
        EXPECT_EQ(*calls, 2);
        EXPECT_GT(stats.fragments, 1000u); // thousands of fragments, two erased calls
    }
}

TEST(ShaderRegistry, TheBuiltInBlinnPhongAliasDrawsTheSameAsItsName) {
    const ShaderRegistry shaders;
    const auto a = load(sphere_scene("shading = \"blinn-phong\""), shaders.catalog());
    const auto b = load(sphere_scene("shading = \"blinn_phong\""), shaders.catalog());
    EXPECT_EQ(b->scene.objects[0].material.shading, "blinn-phong"); // stored by its own name
    EXPECT_TRUE(same_bits(render(*a, shaders, RasterizerKind::reference),
                          render(*b, shaders, RasterizerKind::reference)));
}

TEST(ShaderRegistry, AShadingTheRendererDoesNotHoldIsAnErrorNamingTheObject) {
    const ShaderRegistry shaders = with_toon();
    const auto loaded = load(sphere_scene("shading = \"toon\""), shaders.catalog());
    RenderSettings settings;
    Framebuffer fb = make_framebuffer(loaded->scene);
    raster::DrawStats stats;
    try {
        SceneRenderer(settings).render(loaded->scene, loaded->assets, fb, stats);
        FAIL() << "a toon material drew without a toon shader";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "scene.toml:11:1: object.0.material.shading: 'toon' is "
                                         "not a shader this renderer's registry holds");
    }
}

TEST(ShaderRegistry, RefusesATakenNameAndAnInvalidSchema) {
    ShaderRegistry shaders = with_toon();
    EXPECT_THROW(shaders.add<ToonShader>("toon", {}), std::invalid_argument);
    EXPECT_THROW(shaders.add<ToonShader>("lambert", {}), std::invalid_argument);
    EXPECT_THROW(shaders.alias("lambert", "toon"), std::invalid_argument);
    EXPECT_THROW(shaders.alias("cel", "no-such-shader"), std::invalid_argument);
    const auto refused = [&](ShaderParameter p) {
        try {
            ShaderRegistry(shaders).add<ToonShader>("x", {{std::move(p)}});
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refused(ShaderParameter::integer("bands", 40, 1, 16)),
              "shader 'x', parameter 'bands': the default is outside the range");
    EXPECT_EQ(refused(ShaderParameter::number("color", 1.0f)),
              "shader 'x', parameter 'color': is a key every material has (shading, color, "
              "texture, specular, shininess, wrap)");
    EXPECT_EQ(refused(ShaderParameter::number("k", 0.5f, 1.0, 0.0)),
              "shader 'x', parameter 'k': min is above max");
    EXPECT_EQ(refused({"k", ParameterType::integer, 1.5f, {}, {}}),
              "shader 'x', parameter 'k': the default is not an integer");
    EXPECT_EQ(refused(ShaderParameter::integer("k", 1)), "accepted");
    // A refused add leaves the registry as it was.
    EXPECT_EQ(shaders.catalog().schema("x"), nullptr);
    // Copies are values: adding to one leaves the other alone.
    ShaderRegistry copy = shaders;
    copy.add<ToonShader>("cel", ToonShader::schema());
    EXPECT_NE(copy.find("cel"), nullptr);
    EXPECT_EQ(shaders.find("cel"), nullptr);
}

TEST(ShaderRegistry, ParametersReadTheMaterialsValueElseTheDefaultAndRefuseAnUnknownOne) {
    const ShaderSchema schema = ToonShader::schema();
    const ParameterValues given{{"bands", 7}};
    const ShaderParameters p("toon", schema, given);
    EXPECT_EQ(p.integer("bands"), 7);
    EXPECT_EQ(p.number("rim"), 0.25f);
    EXPECT_THROW((void)p.number("bands"), std::invalid_argument); // an integer, not a number
    try {
        (void)p.color("ink");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "shader 'toon' has no parameter 'ink' that is a colour");
    }
}

// The scene parser checks a material against the catalog it is given, with the scene's usual
// located messages.
std::string parse_error(const std::string& material, const ShaderCatalog& catalog) {
    Diagnostics diagnostics;
    try {
        (void)parse_scene_text(sphere_scene(material), "scene.toml", diagnostics, {}, catalog);
    } catch (const Error& e) {
        return e.what();
    }
    return "parsed";
}

TEST(ShaderRegistry, TheParserChecksTheMaterialsShaderAndParameters) {
    const ShaderCatalog catalog = with_toon().catalog();
    EXPECT_EQ(parse_error("shading = \"toon\", bands = 4", catalog), "parsed");
    EXPECT_EQ(parse_error("shading = \"tooon\"", catalog),
              "scene.toml:13:24: object.0.material.shading: unknown value 'tooon' (did you mean "
              "'toon'?)");
    EXPECT_EQ(parse_error("shading = \"cel\"", catalog),
              "scene.toml:13:24: object.0.material.shading: unknown value 'cel' (expected one of: "
              "unlit, lambert, blinn-phong, blinn_phong, normals, toon)");
    EXPECT_EQ(parse_error("shading = \"toon\", bandz = 4", catalog),
              "scene.toml:13:32: unknown key 'bandz' in object.0.material (did you mean "
              "'bands'?)");
    EXPECT_EQ(parse_error("shading = \"toon\", bands = 4.5", catalog),
              "scene.toml:13:40: object.0.material.bands: expected an integer (got a float)");
    EXPECT_EQ(parse_error("shading = \"toon\", bands = 40", catalog),
              "scene.toml:13:40: object.0.material.bands: must be between 1 and 16 (got 40)");
    EXPECT_EQ(parse_error("shading = \"toon\", rim = -0.5", catalog),
              "scene.toml:13:38: object.0.material.rim: must be between 0 and 1 (got -0.5)");
    EXPECT_EQ(parse_error("shading = \"toon\", rim = \"wide\"", catalog),
              "scene.toml:13:38: object.0.material.rim: expected a number (got a string)");
    EXPECT_EQ(parse_error("shading = \"lambert\", bands = 4", catalog),
              "scene.toml:13:35: unknown key 'bands' in object.0.material (a parameter of the "
              "shader 'toon'; this material's shading is 'lambert')");
    EXPECT_EQ(parse_error("bands = 4", catalog),
              "scene.toml:13:14: unknown key 'bands' in object.0.material (a parameter of the "
              "shader 'toon'; this material's shading is not given (set shading to use it))");
    // Without the toon shader in the catalog, the built-in one knows nothing of it.
    EXPECT_EQ(parse_error("shading = \"toon\"", builtin_shader_catalog()),
              "scene.toml:13:24: object.0.material.shading: unknown value 'toon' (expected one of: "
              "unlit, lambert, blinn-phong, blinn_phong, normals)");
}

TEST(ShaderRegistry, EveryParameterTypeReadsFromTheScene) {
    ShaderRegistry shaders;
    shaders.add<ToonShader>(
        "all",
        {{ShaderParameter::number("n", 0.5f), ShaderParameter::integer("i", 2),
          ShaderParameter::boolean("b", false), ShaderParameter::color("c", glm::vec3(0.1f))}},
        [](const ShaderInputs& in) {
            ToonShader s;
            s.rim = in.parameters.number("n");
            return s;
        });
    Diagnostics diagnostics;
    const Scene scene = parse_scene_text(
        sphere_scene("shading = \"all\", n = 2, i = -3, b = true, c = [1, 0.5, 0]"), "scene.toml",
        diagnostics, {}, shaders.catalog());
    const ParameterValues& values = scene.objects[0].material.parameters;
    EXPECT_EQ(std::get<float>(values.at("n")), 2.0f); // an integer is a number
    EXPECT_EQ(std::get<int>(values.at("i")), -3);
    EXPECT_EQ(std::get<bool>(values.at("b")), true);
    EXPECT_EQ(std::get<glm::vec3>(values.at("c")), glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(parse_error("shading = \"all\", c = [1, -1, 0]", shaders.catalog()),
              "scene.toml:13:39: object.0.material.c: components must be >= 0 (got -1)");
    EXPECT_EQ(parse_error("shading = \"all\", b = 1", shaders.catalog()),
              "scene.toml:13:35: object.0.material.b: expected true or false (got an integer)");
}

} // namespace
} // namespace brougham
