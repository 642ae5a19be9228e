#pragma once
// The shaders a renderer draws materials with, by name: the built-in ones and any a program
// adds, without editing the library.
//
//   brougham::ShaderRegistry shaders;              // unlit, lambert, blinn-phong, normals
//   shaders.add<ToonShader>("toon", {{brougham::ShaderParameter::integer("bands", 3, 1, 16)}});
//   brougham::SceneRenderer renderer(settings, shaders);
//   // a scene's  material = { shading = "toon", bands = 4 }  now draws with ToonShader
//
// A registry is a value: no global or static registration; copies share their entries. It is
// handed to whatever draws (SceneRenderer, and through it render_view, draw_frame, the golden
// check and the frame benchmark) and its catalog() to the scene parser, which checks each
// material's `shading` and parameters against it (parse_scene_file, scene/scene_parser.hpp).
//
// Where the type erasure sits: add<S> instantiates `rasterizer.draw<S>(mesh, shader, settings,
// stats)` — one draw of the rasterizer's open frame — for the tiled and the reference rasterizer in
// the translation unit that calls it, and stores the two instantiations behind one indirect call
// each. A draw of one material range makes the shader from the material (S::from, or the factory
// given to add) and calls the instantiation once; inside it S is a template parameter of the raster
// loop as for any built-in shader, so nothing is erased per fragment or per triangle.
//
// The width it runs at: a registered shader reaches the same dispatch as the built-in ones.
// Its `vertex`, `fragment` (and `fragment_span`, if it has one) are inlined into the tiled
// rasterizer's loops (vertex stage, set-up, tiles), which are compiled once per instruction-set
// tier and chosen at run time with the SIMD target in use (raster/detail/tier_loops.hpp): spans
// of 4 lanes on the x86-64 baseline, 8 with AVX2 or AVX-512. A function it calls out of line (a
// library, its own .cpp) runs as that was compiled: for the baseline, in a build without -march.

#include <concepts>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brougham/assets/material.hpp"
#include "brougham/assets/mesh.hpp"
#include "brougham/assets/shader_schema.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/shading/lighting.hpp"
#include "brougham/shading/surface.hpp"

namespace brougham {

// What a shader is made from at one draw of one material range: the object's matrices, the
// camera, the scene's lights, the material and its parameters. Valid during the draw only
// (the references point into the renderer's frame).
struct ShaderInputs {
    glm::mat4 clip_from_object{1.0f};
    glm::mat4 world_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f};      // inverse transpose of world_from_object's 3×3
    glm::vec3 camera_position{0, 0, 0}; // world space
    const ResolvedMaterial& material;   // colour (diffuse), specular, shininess, textures, …
    SurfaceMaps maps;                   // surface_maps(material): what shade_surface reads
    const LightUniforms& lights;        // the scene's lights, shadow maps attached
    ShaderParameters parameters;        // the material's values, else the schema's defaults
};

// A shader that makes itself from a material: `static S from(const ShaderInputs&)`.
template <class S>
concept ShaderFromInputs = raster::Shader<S> && requires(const ShaderInputs& in) {
    { S::from(in) } -> std::same_as<S>;
};

// One registered shader's draws: the instantiations add<S> made, one per rasterizer.
class ShaderDraws {
public:
    using TiledDraw = std::function<void(raster::TiledRasterizer&, const Mesh&, const ShaderInputs&,
                                         const raster::DrawSettings&, raster::DrawStats&)>;
    using ReferenceDraw =
        std::function<void(raster::ReferenceRasterizer&, const Mesh&, const ShaderInputs&,
                           const raster::DrawSettings&, raster::DrawStats&)>;

    ShaderDraws(TiledDraw tiled, ReferenceDraw reference)
        : tiled_(std::move(tiled))
        , reference_(std::move(reference)) {}

    // Makes the shader from `in` and draws `settings`' triangles of `mesh` with it into the
    // rasterizer's open frame.
    void draw(raster::TiledRasterizer& rasterizer, const Mesh& mesh, const ShaderInputs& in,
              const raster::DrawSettings& settings, raster::DrawStats& stats) const {
        tiled_(rasterizer, mesh, in, settings, stats);
    }
    void draw(raster::ReferenceRasterizer& rasterizer, const Mesh& mesh, const ShaderInputs& in,
              const raster::DrawSettings& settings, raster::DrawStats& stats) const {
        reference_(rasterizer, mesh, in, settings, stats);
    }

private:
    TiledDraw tiled_;
    ReferenceDraw reference_;
};

class ShaderRegistry {
public:
    // The built-in shaders (shading_names in assets/shader_schema.hpp): unlit, lambert,
    // blinn-phong (also spelt blinn_phong), normals; the same names and schemas as
    // builtin_shader_catalog().
    ShaderRegistry();

    // Adds the shader S under `name`, made for each draw by `make(const ShaderInputs&)`, which
    // returns an S. Throws std::invalid_argument when the name is taken or the schema is not
    // valid (validate_shader_schema). Returns *this, so adds chain.
    template <raster::Shader S, class Make>
    requires std::is_invocable_r_v<S, const Make&, const ShaderInputs&> ShaderRegistry&
    add(std::string name, ShaderSchema schema, Make make) {
        auto shared = std::make_shared<const Make>(std::move(make));
        ShaderDraws::TiledDraw tiled =
            [shared](raster::TiledRasterizer& r, const Mesh& mesh, const ShaderInputs& in,
                     const raster::DrawSettings& settings,
                     raster::DrawStats& stats) { r.draw(mesh, S((*shared)(in)), settings, stats); };
        ShaderDraws::ReferenceDraw reference =
            [shared](raster::ReferenceRasterizer& r, const Mesh& mesh, const ShaderInputs& in,
                     const raster::DrawSettings& settings,
                     raster::DrawStats& stats) { r.draw(mesh, S((*shared)(in)), settings, stats); };
        return add_draws(
            std::move(name), std::move(schema),
            std::make_shared<const ShaderDraws>(std::move(tiled), std::move(reference)));
    }

    // The same with the shader's type deduced from the factory: add("toon", schema, make).
    template <class Make>
    requires raster::Shader<std::invoke_result_t<const Make&, const ShaderInputs&>> ShaderRegistry&
    add(std::string name, ShaderSchema schema, Make make) {
        return add<std::invoke_result_t<const Make&, const ShaderInputs&>>(
            std::move(name), std::move(schema), std::move(make));
    }

    // The same for a shader that makes itself: S::from(inputs).
    template <ShaderFromInputs S>
    ShaderRegistry& add(std::string name, ShaderSchema schema = {}) {
        return add<S>(std::move(name), std::move(schema),
                      [](const ShaderInputs& in) { return S::from(in); });
    }

    // A second name for a registered shader. Throws std::invalid_argument when `alias` is
    // taken or `name` is not registered.
    ShaderRegistry& alias(std::string alias, std::string_view name);

    // The names and schemas, for the scene parser (parse_scene_file).
    const ShaderCatalog& catalog() const { return catalog_; }

    // The draws of the shader `name` (or an alias) names; null when none does.
    const ShaderDraws* find(std::string_view name) const;

private:
    ShaderRegistry& add_draws(std::string name, ShaderSchema schema,
                              std::shared_ptr<const ShaderDraws> draws);

    ShaderCatalog catalog_;
    // By the shader's own name (aliases resolve through the catalog).
    std::vector<std::pair<std::string, std::shared_ptr<const ShaderDraws>>> draws_;
};

} // namespace brougham
