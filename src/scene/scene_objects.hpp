#pragma once
// Reading the scene's `[[object]]` tables (see scene_parser.cpp for the other sections).

#include <filesystem>
#include <vector>

#include "brougham/assets/shader_schema.hpp"
#include "brougham/scene/scene.hpp"
#include "scene/scene_reader.hpp"

namespace brougham {

// Every `[[object]]` of the scene's top-level table, validated; meshes and textures resolved
// against `folder` (the scene file's); each material's shader and parameters checked against
// `shaders`. Fails when there is none.
std::vector<SceneObject> read_scene_objects(const TableReader& root,
                                            const std::filesystem::path& folder,
                                            const ShaderCatalog& shaders);

} // namespace brougham
