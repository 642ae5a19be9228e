#include "brougham/scene/scene_assets.hpp"

#include <filesystem>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/assets/texture_cache.hpp"
#include "brougham/core/regular_file.hpp"

namespace brougham {

SceneAssets load_scene_assets(const Scene& scene, MeshCache& cache, Diagnostics& diagnostics) {
    SceneAssets assets;
    TextureCache textures;
    assets.objects.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const std::string key = "object." + std::to_string(i) + ".mesh";
        std::error_code ec;
        if (!std::filesystem::is_regular_file(object.mesh, ec)) {
            const std::string kind = file_kind(object.mesh);
            throw Error(object.mesh_where,
                        key + ": cannot open '" + object.mesh.string() + "': " +
                            (kind == "no such file" ? kind : "it is " + kind + ", not a file"));
        }
        ObjectAssets loaded;
        try {
            loaded.mesh = cache.load(object.mesh, object.normals, diagnostics);
        } catch (const Error& error) {
            // The OBJ's own location first, then which object of the scene named it.
            throw Error(error.where(), error.message() + "; named by " + key + " at " +
                                           object.mesh_where.to_string());
        }
        if (object.fit) loaded.object_from_mesh = fit_matrix(*loaded.mesh);
        loaded.materials = resolve_object_materials(*loaded.mesh, object.material, object.where,
                                                    textures, diagnostics);
        assets.objects.push_back(std::move(loaded));
    }
    return assets;
}

} // namespace brougham
