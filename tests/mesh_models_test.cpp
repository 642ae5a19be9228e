// Every .obj under BROUGHAM_MODELS_DIR (default ../shared/models) loads or fails with an Error
// naming the file: no crash, each under 10 s (docs/meshes.md, "What is checked";
// docs/robustness.md).

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/assets/mesh_loader.hpp"
#include "brougham/assets/mesh_normals.hpp"

namespace brougham {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shared_objs() {
    std::vector<fs::path> files;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(BROUGHAM_MODELS_DIR, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file() && it->path().extension() == ".obj") files.push_back(it->path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(MeshModels, EverySharedObjLoadsOrFailsCleanly) {
    if (!fs::is_directory(BROUGHAM_MODELS_DIR))
        GTEST_SKIP() << "BROUGHAM_MODELS_DIR (" << BROUGHAM_MODELS_DIR << ") is absent";
    const std::vector<fs::path> files = shared_objs();
    ASSERT_FALSE(files.empty());
    std::size_t loaded = 0, failed = 0;
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        const auto start = std::chrono::steady_clock::now();
        Diagnostics diagnostics;
        try {
            const Mesh mesh = load_obj(file, diagnostics);
            // Derived data must hold together too.
            for (std::uint32_t v : mesh.indices) ASSERT_LT(v, mesh.vertex_count());
            std::uint32_t covered = 0;
            for (const MaterialRange& r : mesh.material_ranges) {
                EXPECT_EQ(r.first_triangle, covered);
                EXPECT_LT(r.material, static_cast<int>(mesh.materials.size()));
                covered += r.triangle_count;
            }
            EXPECT_EQ(covered, mesh.triangle_count());
            const Mesh shaded = with_normals(mesh, NormalsMode::automatic);
            EXPECT_EQ(shaded.normals.size(), shaded.vertex_count());
            (void)with_normals(mesh, NormalsMode::smooth);
            (void)fit_matrix(mesh);
            ++loaded;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
                << e.what();
            ++failed;
        }
        const auto seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_LT(seconds, 10.0);
    }
    std::printf("[ models   ] %zu loaded, %zu failed cleanly\n", loaded, failed);
}

// The meshes the project ships load without a warning, with what generate_meshes.py promises.
TEST(MeshModels, ShippedMeshesLoadCleanly) {
    const fs::path folder = fs::path(BROUGHAM_SOURCE_DIR) / "scenes" / "meshes";
    struct Expected {
        const char* file;
        std::size_t triangles;
        bool normals, uvs;
    };
    const Expected expected[] = {{"uv_sphere.obj", 64 * 30 * 2 + 2 * 64, true, true},
                                 {"torus.obj", 64 * 24 * 2, true, true},
                                 {"cube.obj", 12, true, true},
                                 {"plane.obj", 128, false, true},
                                 {"spot/cow.obj", 5856, false, true}};
    for (const Expected& e : expected) {
        SCOPED_TRACE(e.file);
        Diagnostics diagnostics;
        const Mesh mesh = load_obj(folder / e.file, diagnostics);
        EXPECT_TRUE(diagnostics.warnings().empty());
        EXPECT_EQ(mesh.triangle_count(), e.triangles);
        EXPECT_EQ(has_vertex_normals(mesh), e.normals);
        EXPECT_EQ(mesh.uvs.size(), e.uvs ? mesh.vertex_count() : 0u);
        // Closed, outward-facing shapes: the signed volume is positive.
        if (e.normals) {
            double volume = 0;
            for (std::size_t c = 0; c < mesh.indices.size(); c += 3)
                volume += glm::dot(mesh.positions[mesh.indices[c]],
                                   glm::cross(mesh.positions[mesh.indices[c + 1]],
                                              mesh.positions[mesh.indices[c + 2]])) /
                          6.0;
            EXPECT_GT(volume, 0.0);
        }
    }
    // The sphere's uv seam is one position with two uvs: smooth normals must not crease.
    Diagnostics diagnostics;
    const Mesh sphere = load_obj(folder / "uv_sphere.obj", diagnostics);
    const std::uint32_t positions =
        *std::max_element(sphere.position_ids.begin(), sphere.position_ids.end()) + 1;
    EXPECT_EQ(positions, 2u + 31u * 64u);
    EXPECT_GT(sphere.vertex_count(), positions); // seam and pole vertices are split by uv
    const Mesh smooth = with_normals(sphere, NormalsMode::smooth);
    for (std::size_t v = 0; v < smooth.vertex_count(); ++v)
        EXPECT_GT(glm::dot(smooth.normals[v], glm::normalize(smooth.positions[v])), 0.999f) << v;

    const Mesh cow = load_obj(folder / "spot" / "cow.obj", diagnostics);
    ASSERT_EQ(cow.materials.size(), 1u);
    EXPECT_EQ(cow.materials[0].diffuse_texture, folder / "spot" / "cow_texture.png");
    EXPECT_TRUE(fs::is_regular_file(cow.materials[0].diffuse_texture));
    EXPECT_EQ(cow.materials[0].diffuse, glm::vec3(1.0f));
    EXPECT_EQ(cow.materials[0].shininess, 10.0f);
}

} // namespace
} // namespace brougham
