// with_normals: file, flat, smooth (welded across uv seams), automatic.

#include "brougham/assets/mesh_normals.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "brougham/core/diagnostics.hpp"

namespace brougham {
namespace {

// Two triangles folded 90° along the shared edge (0,0,0)–(1,0,0): one in the z = 0 plane
// facing +z, one in the y = 0 plane facing −y... as a uv seam: the shared edge's vertices are
// duplicated (different uvs), with the same position_ids.
Mesh folded_with_seam() {
    Mesh m;
    m.path = "folded.obj";
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 2}};
    m.uvs = {{0, 0}, {1, 0}, {0, 1}, {0, 0.5f}, {1, 0.5f}, {0, 0}};
    m.position_ids = {0, 1, 2, 0, 1, 3};
    m.indices = {0, 1, 2, 4, 3, 5};
    m.material_ranges = {{0, 2, -1}};
    return m;
}

TEST(MeshNormals, FlatNormalOfAKnownTriangle) {
    Mesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 0, -3}}; // counter-clockwise seen from +y
    m.indices = {0, 1, 2};
    m.position_ids = {0, 1, 2};
    const Mesh flat = with_normals(m, NormalsMode::flat);
    ASSERT_EQ(flat.normals.size(), 3u);
    for (const glm::vec3& n : flat.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

TEST(MeshNormals, FlatUnsharesVerticesAndKeepsAttributes) {
    const Mesh m = folded_with_seam();
    const Mesh flat = with_normals(m, NormalsMode::flat);
    ASSERT_EQ(flat.vertex_count(), 6u);
    EXPECT_EQ(flat.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(flat.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(flat.normals[3], glm::vec3(0, 1, 0)); // (1,0,0),(0,0,0),(0,0,2): faces +y
    EXPECT_EQ(flat.uvs[3], m.uvs[4]);
    EXPECT_EQ(flat.position_ids, (std::vector<std::uint32_t>{0, 1, 2, 1, 0, 3}));
    EXPECT_EQ(flat.material_ranges.size(), 1u);
}

TEST(MeshNormals, ZeroAreaFaceGetsZeroNormal) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    m.indices = {0, 1, 2};
    const Mesh flat = with_normals(m, NormalsMode::flat);
    EXPECT_EQ(flat.normals[0], glm::vec3(0));
    const Mesh smooth = with_normals(m, NormalsMode::smooth);
    EXPECT_EQ(smooth.normals[0], glm::vec3(0));
}

TEST(MeshNormals, SmoothWeldsAcrossAUvSeamByAreaWeight) {
    const Mesh smooth = with_normals(folded_with_seam(), NormalsMode::smooth);
    ASSERT_EQ(smooth.normals.size(), 6u);
    // Shared edge: (0,0,1)·area 0.5·2 + (0,1,0)·area 1·2 → normalize(0, 2, 1).
    const glm::vec3 expected = glm::normalize(glm::vec3(0, 2, 1));
    for (int v : {0, 1, 3, 4}) {
        EXPECT_NEAR(smooth.normals[v].x, expected.x, 1e-6f) << v;
        EXPECT_NEAR(smooth.normals[v].y, expected.y, 1e-6f) << v;
        EXPECT_NEAR(smooth.normals[v].z, expected.z, 1e-6f) << v;
    }
    EXPECT_EQ(smooth.normals[0], smooth.normals[3]); // the seam does not crease
    EXPECT_EQ(smooth.normals[2], glm::vec3(0, 0, 1));
    EXPECT_EQ(smooth.normals[5], glm::vec3(0, 1, 0));
    EXPECT_EQ(smooth.indices, folded_with_seam().indices);
}

TEST(MeshNormals, AutomaticPicksFileOrFlat) {
    Mesh m = folded_with_seam();
    EXPECT_EQ(resolve_normals_mode(m, NormalsMode::automatic), NormalsMode::flat);
    EXPECT_EQ(with_normals(m, NormalsMode::automatic).vertex_count(), 6u);
    EXPECT_EQ(with_normals(m, NormalsMode::automatic).normals[0], glm::vec3(0, 0, 1));
    m.normals.assign(m.positions.size(), glm::vec3(1, 0, 0));
    EXPECT_EQ(resolve_normals_mode(m, NormalsMode::automatic), NormalsMode::file);
    const Mesh file = with_normals(m, NormalsMode::automatic);
    EXPECT_EQ(file.normals, m.normals);
    EXPECT_EQ(file.indices, m.indices);
}

TEST(MeshNormals, FileModeWithoutNormalsIsAnErrorNamingTheFile) {
    try {
        with_normals(folded_with_seam(), NormalsMode::file);
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "folded.obj: normals = \"file\", but the file has no normals for every face "
                  "corner (use \"auto\", \"flat\" or \"smooth\")");
    }
}

} // namespace
} // namespace brougham
