// world_from_object = T · R(q) · S and its normal matrix.

#include "brougham/math/transform.hpp"

#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "support/quaternion_oracle.hpp"

namespace brougham {
namespace {

using test::max_abs_diff;
using test::RandomCases;

constexpr float pi = std::numbers::pi_v<float>;

TEST(Transform, WorldFromObjectIsTranslateRotateScale) {
    RandomCases random(40);
    float worst = 0;
    for (int i = 0; i < test::random_cases; ++i) {
        Transform t;
        t.position = random.vec3(-10, 10);
        t.orientation = random.unit_quaternion();
        t.scale = random.vec3(0.1f, 3);
        const glm::mat4 expected = glm::translate(glm::mat4(1), t.position) *
                                   glm::mat4_cast(test::to_glm(t.orientation)) *
                                   glm::scale(glm::mat4(1), t.scale);
        worst = std::max(worst, max_abs_diff(t.world_from_object(), expected));
    }
    EXPECT_LE(worst, test::glm_tolerance);
}

TEST(Transform, KnownPointLandsAtAnalyticSpot) {
    Transform t;
    t.position = {1, 2, 3};
    t.orientation = Quaternion::from_axis_angle({0, 0, 1}, pi / 2);
    t.scale = {2, 1, 1};
    // (1, 0, 0) scales to (2, 0, 0), turns 90° about z to (0, 2, 0), moves to (1, 4, 3).
    const glm::vec4 p = t.world_from_object() * glm::vec4(1, 0, 0, 1);
    EXPECT_LE(max_abs_diff(glm::vec3(p), glm::vec3(1, 4, 3)), 1e-6f);
    EXPECT_EQ(p.w, 1.0f);
}

TEST(Transform, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
    RandomCases random(41);
    float worst = 0, worst_naive = 0;
    for (int i = 0; i < test::random_cases; ++i) {
        Transform t;
        t.position = random.vec3(-5, 5);
        t.orientation = random.unit_quaternion();
        t.scale = random.vec3(0.2f, 4);
        // A surface through the origin spanned by tangents a, b; its normal is a × b.
        const glm::vec3 a = random.vec3(), b = random.vec3();
        const glm::vec3 n = glm::cross(a, b);
        if (glm::length(n) < 0.1f) continue;
        const glm::mat3 m(t.world_from_object());
        const glm::vec3 ta = glm::normalize(m * a), tb = glm::normalize(m * b);
        const glm::vec3 tn = glm::normalize(t.normal_matrix() * n);
        worst = std::max({worst, std::fabs(glm::dot(tn, ta)), std::fabs(glm::dot(tn, tb))});
        const glm::vec3 naive = glm::normalize(m * n); // the mistake the normal matrix avoids
        worst_naive = std::max(worst_naive, std::fabs(glm::dot(naive, ta)));
    }
    EXPECT_LE(worst, 1e-4f);
    EXPECT_GT(worst_naive, 0.1f);
}

TEST(Transform, MirroringScaleIsDetected) {
    Transform t;
    EXPECT_FALSE(t.mirrors());
    t.scale = {1, -1, 1};
    EXPECT_TRUE(t.mirrors());
    EXPECT_LT(glm::determinant(glm::mat3(t.world_from_object())), 0.0f);
    t.scale = {-1, -1, 1};
    EXPECT_FALSE(t.mirrors());
}

} // namespace
} // namespace brougham
