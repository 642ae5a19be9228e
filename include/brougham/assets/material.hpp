#pragma once
// A material resolved for drawing: the MTL's values, overridden key by key by the scene's
// inline `material = { … }`, with its textures loaded (through a TextureCache, so a file used by
// several materials or objects is read once).
//
// Key by key (scene key ⟵ MTL key ⟵ default):
//   shading    material.shading (a shader's name, shader_schema.hpp) ⟵ blinn-phong when the
//              MTL gives Ks ≠ 0 and Ns > 0, else lambert ⟵ lambert
//   parameters the material's values for its shader's parameters (the scene's only; a shader
//              reads a missing one as its schema's default)
//   colour Kd  material.color   ⟵ Kd ⟵ 0.8 grey, or white when the material has a texture
//   texture    material.texture (relative to the scene) ⟵ map_Kd (relative to its MTL) ⟵ none
//   specular   material.specular ⟵ Ks ⟵ 0 (0.5 grey for blinn-phong without any Ks)
//   shininess  material.shininess ⟵ Ns when > 0 ⟵ 32
//   Ka         — ⟵ Ka (reflects the scene's ambient light) ⟵ the albedo itself
//   d, map_d   — ⟵ d, map_d: an alpha-test cut-out (surface.hpp) ⟵ opaque
//   wrap       material.wrap ⟵ map_Kd's `-clamp on` ⟵ repeat (for map_Kd and map_d alike)
// Colour textures (map_Kd, material.texture) are sRGB-decoded; map_d is data. A texture that
// cannot be read is reported (an Error under --strict) and drawn as the magenta/black checker
// with a white Kd, so it shows. So is a material that `usemtl` names but no MTL defines
// (MeshMaterial::defined false, reported by the loader): it resolves as the default material
// with the checker for its texture, unless the scene gives material.texture.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "brougham/assets/mesh.hpp"
#include "brougham/assets/shader_schema.hpp"
#include "brougham/assets/texture.hpp"
#include "brougham/assets/texture_cache.hpp"
#include "brougham/assets/wrap_mode.hpp"
#include "brougham/core/diagnostics.hpp"

namespace brougham {

// The scene's inline material: each key present overrides the MTL's value. `shading` names a
// shader (the built-in ones: shading_names in shader_schema.hpp; any other a renderer's
// registry holds), `parameters` are the values the material gives that shader's parameters.
struct MaterialOverride {
    std::optional<std::string> shading;
    ParameterValues parameters;
    std::optional<glm::vec3> color; // linear RGB
    std::optional<std::filesystem::path> texture;
    std::optional<glm::vec3> specular;
    std::optional<float> shininess;
    std::optional<WrapMode> wrap;
};

struct ResolvedMaterial {
    std::string name;                             // the MTL name, empty for the default material
    std::string shading{shading_names::lambert};  // the shader's name (as the scene gives it)
    ParameterValues parameters;                   // for the shader's parameters (shader_schema.hpp)
    glm::vec3 diffuse{0.8f, 0.8f, 0.8f};          // Kd, linear
    glm::vec3 specular{0, 0, 0};                  // Ks
    float shininess = 32.0f;                      // Ns
    std::optional<glm::vec3> ambient;             // Ka; unset: the albedo reflects ambient light
    float dissolve = 1.0f;                        // d
    std::shared_ptr<const Texture> color_texture; // map_Kd / material.texture, may be null
    std::shared_ptr<const Texture> alpha_texture; // map_d, may be null
    WrapMode wrap = WrapMode::repeat;
};

// One object's materials: one per MTL material of its mesh, and the default for faces that
// name none (MaterialRange::material < 0).
struct ObjectMaterials {
    std::vector<ResolvedMaterial> by_index; // parallel to Mesh::materials
    ResolvedMaterial fallback;              // for material index −1

    const ResolvedMaterial& of(int material) const {
        return material >= 0 && std::size_t(material) < by_index.size()
                   ? by_index[std::size_t(material)]
                   : fallback;
    }
};

// `mtl` may be null (no MTL material). `mesh_file` and `scene_where` name where the texture
// paths came from in messages.
ResolvedMaterial resolve_material(const MeshMaterial* mtl, const MaterialOverride& scene,
                                  TextureCache& textures, Diagnostics& diagnostics,
                                  const FileLoc& mesh_file, const FileLoc& scene_where);

// Every material of `mesh` that some face uses, each overridden by `scene` (an object's inline
// material, written at `scene_where`); the others keep the default.
ObjectMaterials resolve_object_materials(const Mesh& mesh, const MaterialOverride& scene,
                                         const FileLoc& scene_where, TextureCache& textures,
                                         Diagnostics& diagnostics);

} // namespace brougham
