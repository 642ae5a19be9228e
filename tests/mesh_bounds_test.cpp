// mesh_bounds / fit_matrix: llvmpipe_ref's --fit definition.

#include "brougham/assets/mesh_bounds.hpp"

#include <cmath>

#include <glm/vec4.hpp>
#include <gtest/gtest.h>

namespace brougham {
namespace {

// A 2 × 4 × 6 box from (1, 2, 3) to (3, 6, 9), plus a far vertex no triangle uses.
Mesh box() {
    Mesh m;
    m.positions = {{1, 2, 3}, {3, 6, 9}, {1, 6, 3}, {100, 100, 100}};
    m.indices = {0, 1, 2};
    return m;
}

TEST(MeshBounds, CentreAndRadiusOverUsedVertices) {
    const MeshBounds b = mesh_bounds(box());
    ASSERT_FALSE(b.empty);
    EXPECT_EQ(b.min, glm::vec3(1, 2, 3));
    EXPECT_EQ(b.max, glm::vec3(3, 6, 9));
    EXPECT_EQ(b.center, glm::vec3(2, 4, 6));
    EXPECT_FLOAT_EQ(b.radius, std::sqrt(1.0f + 4.0f + 9.0f));
}

TEST(MeshBounds, FitMatrixMapsIntoTheUnitSphere) {
    const glm::mat4 fit = fit_matrix(box());
    const float r = std::sqrt(14.0f);
    const glm::vec4 centre = fit * glm::vec4(2, 4, 6, 1);
    EXPECT_NEAR(glm::length(glm::vec3(centre)), 0.0f, 1e-6f);
    const glm::vec4 corner = fit * glm::vec4(3, 6, 9, 1);
    EXPECT_NEAR(corner.x, 1.0f / r, 1e-6f);
    EXPECT_NEAR(corner.y, 2.0f / r, 1e-6f);
    EXPECT_NEAR(corner.z, 3.0f / r, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec3(corner)), 1.0f, 1e-6f);
    EXPECT_EQ(fit[3][3], 1.0f);
}

TEST(MeshBounds, DegenerateMeshes) {
    EXPECT_EQ(fit_matrix(Mesh{}), glm::mat4(1.0f));
    EXPECT_TRUE(mesh_bounds(Mesh{}).empty);
    Mesh point;
    point.positions = {{5, 5, 5}};
    point.indices = {0, 0, 0};
    const glm::vec4 p = fit_matrix(point) * glm::vec4(5, 5, 5, 1);
    EXPECT_EQ(p, glm::vec4(0, 0, 0, 1));
}

} // namespace
} // namespace brougham
