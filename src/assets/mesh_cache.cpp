#include "brougham/assets/mesh_cache.hpp"

#include <system_error>

#include "brougham/assets/mesh_loader.hpp"
#include "brougham/assets/mesh_normals.hpp"

namespace brougham {

std::filesystem::path mesh_file_key(const std::filesystem::path& file) {
    std::error_code ec;
    std::filesystem::path key = std::filesystem::weakly_canonical(file, ec);
    if (ec) key = std::filesystem::absolute(file, ec).lexically_normal();
    if (ec) key = file.lexically_normal();
    return key;
}

std::shared_ptr<const Mesh> MeshCache::load(const std::filesystem::path& file,
                                            Diagnostics& diagnostics) {
    const std::filesystem::path key = mesh_file_key(file);
    if (auto found = meshes_.find(key); found != meshes_.end()) return found->second;
    auto mesh = std::make_shared<const Mesh>(load_obj(file, diagnostics));
    meshes_.emplace(key, mesh);
    return mesh;
}

std::shared_ptr<const Mesh> MeshCache::load(const std::filesystem::path& file, NormalsMode mode,
                                            Diagnostics& diagnostics) {
    std::shared_ptr<const Mesh> base = load(file, diagnostics);
    const NormalsMode resolved = resolve_normals_mode(*base, mode);
    if (resolved == NormalsMode::file) {
        // (with_normals throws the "no normals" error for an explicit `file`.)
        if (!has_vertex_normals(*base) && !base->positions.empty()) (void)with_normals(*base, mode);
        return base;
    }
    const auto key = std::make_pair(mesh_file_key(file), resolved);
    if (auto found = variants_.find(key); found != variants_.end()) return found->second;
    auto variant = std::make_shared<const Mesh>(with_normals(*base, resolved));
    variants_.emplace(key, variant);
    return variant;
}

void MeshCache::clear() {
    meshes_.clear();
    variants_.clear();
}

} // namespace brougham
