#pragma once
// Meshes loaded once however many objects use them, and their normal variants.
//
// The caller owns the cache (no global state) and keeps it alive while the meshes are drawn;
// the meshes themselves are shared, immutable and outlive the cache if a caller holds them.
// Files are keyed by mesh_file_key, so "a/../m.obj" and "m.obj" are one file. A file that fails to
// load throws each time it is asked for (nothing is cached). Not thread-safe: one thread loads the
// scene.

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>

#include "brougham/assets/mesh.hpp"
#include "brougham/assets/mesh_normals.hpp"
#include "brougham/core/diagnostics.hpp"

namespace brougham {

// The key a mesh file is loaded under: its std::filesystem::weakly_canonical path (else the
// absolute, else the given path, lexically normalised). Whatever counts mesh files counts them
// by this key, as the cache loads them.
std::filesystem::path mesh_file_key(const std::filesystem::path& file);

class MeshCache {
public:
    // The mesh as the file has it (load_obj), loaded on first use. Warnings go to `diagnostics`
    // once, when the file is loaded.
    std::shared_ptr<const Mesh> load(const std::filesystem::path& file, Diagnostics& diagnostics);

    // The mesh with normals as `mode` says (with_normals), computed once per (file, mode).
    // Where the mode means the file's normals, this is the same object as load(file).
    std::shared_ptr<const Mesh> load(const std::filesystem::path& file, NormalsMode mode,
                                     Diagnostics& diagnostics);

    std::size_t files_loaded() const { return meshes_.size(); } // distinct files parsed
    // The steps' times of every file loaded, summed; `post` includes the normal variants made.
    MeshLoadTimes load_times() const;
    void clear();

private:
    std::map<std::filesystem::path, std::shared_ptr<const Mesh>> meshes_;
    std::map<std::pair<std::filesystem::path, NormalsMode>, std::shared_ptr<const Mesh>> variants_;
    double normals_ms_ = 0; // making the variants
};

} // namespace brougham
