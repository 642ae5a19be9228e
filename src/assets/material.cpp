#include "brougham/assets/material.hpp"

namespace brougham {
namespace {

bool nonzero(const glm::vec3& v) {
    return v.x != 0.0f || v.y != 0.0f || v.z != 0.0f;
}

bool is_blinn_phong(std::string_view shading) {
    return shading == shading_names::blinn_phong || shading == shading_names::blinn_phong_alias;
}

} // namespace

ResolvedMaterial resolve_material(const MeshMaterial* mtl, const MaterialOverride& scene,
                                  TextureCache& textures, Diagnostics& diagnostics,
                                  const FileLoc& mesh_file, const FileLoc& scene_where) {
    ResolvedMaterial m;
    // A `usemtl` name no MTL defines (reported by the loader): the default material, drawn
    // with the checker unless the scene gives a texture.
    const bool undefined = mtl && !mtl->defined;
    if (undefined) {
        m.name = mtl->name;
        mtl = nullptr;
    }
    if (mtl) {
        m.name = mtl->name;
        m.diffuse = mtl->diffuse;
        m.specular = mtl->specular;
        if (mtl->shininess > 0.0f) m.shininess = mtl->shininess;
        m.ambient = mtl->ambient;
        m.dissolve = mtl->dissolve;
        m.wrap = mtl->diffuse_wrap;
        m.shading = nonzero(mtl->specular) && mtl->shininess > 0.0f ? shading_names::blinn_phong
                                                                    : shading_names::lambert;
    }
    if (scene.shading) m.shading = *scene.shading;
    m.parameters = scene.parameters;
    if (scene.wrap) m.wrap = *scene.wrap;

    // Textures: the scene's path wins over map_Kd; each through the cache (loaded once).
    bool texture_failed = false;
    auto load = [&](const std::filesystem::path& file, ColorSpace space, const FileLoc& referrer) {
        std::shared_ptr<const Texture> t = textures.load(file, space, diagnostics, referrer);
        texture_failed = texture_failed || t == textures.fallback();
        return t;
    };
    FileLoc mtl_referrer = mesh_file;
    if (mtl) mtl_referrer.file += " (material \"" + mtl->name + "\")";
    if (scene.texture)
        m.color_texture = load(*scene.texture, ColorSpace::srgb, scene_where);
    else if (mtl && !mtl->diffuse_texture.empty())
        m.color_texture = load(mtl->diffuse_texture, ColorSpace::srgb, mtl_referrer);
    else if (undefined) {
        m.color_texture = textures.fallback();
        texture_failed = true;
    }
    if (mtl && !mtl->alpha_texture.empty())
        m.alpha_texture = load(mtl->alpha_texture, ColorSpace::mask, mtl_referrer);
    if (m.alpha_texture == textures.fallback()) m.alpha_texture = nullptr; // keep it opaque

    if (scene.color)
        m.diffuse = *scene.color;
    else if (!mtl && m.color_texture)
        m.diffuse = glm::vec3(1.0f);                 // the texture as it is
    if (texture_failed) m.diffuse = glm::vec3(1.0f); // the checker must show

    if (scene.specular)
        m.specular = *scene.specular;
    else if (is_blinn_phong(m.shading) && !nonzero(m.specular) && !mtl)
        m.specular = glm::vec3(0.5f);
    if (scene.shininess) m.shininess = *scene.shininess;
    return m;
}

ObjectMaterials resolve_object_materials(const Mesh& mesh, const MaterialOverride& scene,
                                         const FileLoc& scene_where, TextureCache& textures,
                                         Diagnostics& diagnostics) {
    ObjectMaterials out;
    const FileLoc mesh_file{mesh.path.string()};
    // Only the materials some face uses are resolved (an MTL may define many unused ones
    // whose textures need not load); the others keep the default.
    std::vector<bool> used(mesh.materials.size(), false);
    bool default_used = mesh.material_ranges.empty();
    for (const MaterialRange& range : mesh.material_ranges) {
        if (range.material >= 0 && std::size_t(range.material) < used.size())
            used[std::size_t(range.material)] = true;
        else
            default_used = true;
    }
    out.by_index.resize(mesh.materials.size());
    for (std::size_t i = 0; i < mesh.materials.size(); ++i)
        if (used[i])
            out.by_index[i] = resolve_material(&mesh.materials[i], scene, textures, diagnostics,
                                               mesh_file, scene_where);
    if (default_used)
        out.fallback =
            resolve_material(nullptr, scene, textures, diagnostics, mesh_file, scene_where);
    return out;
}

} // namespace brougham
