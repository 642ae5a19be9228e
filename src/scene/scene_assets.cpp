#include "brougham/scene/scene_assets.hpp"

#include <filesystem>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/assets/texture_cache.hpp"

namespace brougham {

SceneAssets load_scene_assets(const Scene& scene, MeshCache& cache, Diagnostics& diagnostics) {
    SceneAssets assets;
    TextureCache textures;
    assets.objects.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        std::error_code ec;
        // The key as --set spells it: object.<index>.mesh.
        if (!std::filesystem::is_regular_file(object.mesh, ec))
            throw Error(object.mesh_where, "object." + std::to_string(i) + ".mesh: cannot open '" +
                                               object.mesh.string() + "': no such file");
        ObjectAssets loaded;
        loaded.mesh = cache.load(object.mesh, object.normals, diagnostics);
        if (object.fit) loaded.object_from_mesh = fit_matrix(*loaded.mesh);
        loaded.materials = resolve_object_materials(*loaded.mesh, object.material, object.where,
                                                    textures, diagnostics);
        assets.objects.push_back(std::move(loaded));
    }
    return assets;
}

} // namespace brougham
