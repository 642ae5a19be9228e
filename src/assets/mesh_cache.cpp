#include "brougham/assets/mesh_cache.hpp"

#include <system_error>

#include "brougham/assets/mesh_loader.hpp"
#include "brougham/assets/mesh_normals.hpp"
#include "brougham/core/stopwatch.hpp"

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
    Stopwatch normals;
    auto variant = std::make_shared<const Mesh>(with_normals(*base, resolved));
    normals_ms_ += normals.elapsed_ms();
    variants_.emplace(key, variant);
    return variant;
}

MeshLoadTimes MeshCache::load_times() const {
    MeshLoadTimes sum;
    for (const auto& [key, mesh] : meshes_) {
        sum.read += mesh->load_ms.read;
        sum.prepare += mesh->load_ms.prepare;
        sum.parse += mesh->load_ms.parse;
        sum.post += mesh->load_ms.post;
    }
    sum.post += normals_ms_;
    return sum;
}

void MeshCache::clear() {
    meshes_.clear();
    variants_.clear();
    normals_ms_ = 0;
}

} // namespace brougham
