// Every .obj under ../shared/models loads or fails with an Error naming the file: no crash,
// each under 10 s (DESIGN §8 traps; issue 10, item 3).

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/mesh_bounds.hpp"
#include "brougham/mesh_loader.hpp"
#include "brougham/mesh_normals.hpp"

namespace brougham {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shared_objs() {
    std::vector<fs::path> files;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(BROUGHAM_SHARED_MODELS, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file() && it->path().extension() == ".obj") files.push_back(it->path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(MeshModels, EverySharedObjLoadsOrFailsCleanly) {
    if (!fs::is_directory(BROUGHAM_SHARED_MODELS))
        GTEST_SKIP() << "no shared models folder at " << BROUGHAM_SHARED_MODELS;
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

} // namespace
} // namespace brougham
