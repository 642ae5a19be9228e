#pragma once
// What a scene needs loaded before it can be drawn: one mesh per object (shared between
// objects that name the same file and normals mode), its fit matrix and its resolved
// materials (textures loaded once per scene, shared between materials and objects).

#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>

#include "brougham/assets/material.hpp"
#include "brougham/assets/mesh.hpp"
#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/scene/scene.hpp"

namespace brougham {

struct ObjectAssets {
    std::shared_ptr<const Mesh> mesh; // with the object's normals mode applied
    glm::mat4 object_from_mesh{1.0f}; // fit_matrix(mesh) when `fit = true`, else identity
    ObjectMaterials materials;        // the MTL ⊕ the object's override (material.hpp)
};

struct SceneAssets {
    std::vector<ObjectAssets> objects; // parallel to Scene::objects
};

// Loads every object's mesh through `cache`. Errors name the mesh file; when the loader gives
// no location the object's `mesh` key in the scene is named instead.
SceneAssets load_scene_assets(const Scene& scene, MeshCache& cache, Diagnostics& diagnostics);

} // namespace brougham
