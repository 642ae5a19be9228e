// The camera: view matrices (look-at and orientation), projections, and a known point landing
// where the analytic answer says through clip_from_world * world_from_object.

#include "brougham/math/camera.hpp"

#include <limits>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "brougham/math/transform.hpp"
#include "support/quaternion_oracle.hpp"

namespace brougham {
namespace {

using test::max_abs_diff;
using test::RandomCases;

constexpr float pi = std::numbers::pi_v<float>;

// Normalized device coordinates of an object-space point.
glm::vec3 ndc(const Camera& camera, float aspect, const Transform& object, glm::vec3 p) {
    const glm::vec4 clip =
        camera.clip_from_world(aspect) * object.world_from_object() * glm::vec4(p, 1);
    return glm::vec3(clip) / clip.w;
}

TEST(Camera, PerspectivePointLandsAtAnalyticSpot) {
    Camera camera; // at the origin looking down −z
    camera.fov_y = pi / 2;
    camera.near = 1;
    camera.far = 10;
    Transform object;
    object.position = {0, 0, -2};
    // (1, 0.5, 0) in the object is (1, 0.5, −2) in the world: depth 2, tan(fov/2) = 1, aspect 2.
    // x = 1 / (2 · 2), y = 0.5 / 2, z = (f+n)/(f−n) − 2fn/((f−n)·d) = 11/9 − 20/18 = 1/9.
    EXPECT_LE(max_abs_diff(ndc(camera, 2, object, {1, 0.5f, 0}), glm::vec3(0.25f, 0.25f, 1 / 9.0f)),
              1e-6f);
    // Near and far planes land on z = −1 and z = +1 (OpenGL clip space).
    EXPECT_NEAR(ndc(camera, 2, Transform{}, {0, 0, -1}).z, -1.0f, 1e-6f);
    EXPECT_NEAR(ndc(camera, 2, Transform{}, {0, 0, -10}).z, 1.0f, 1e-5f);
}

TEST(Camera, TurnedCameraSeesAlongItsOwnMinusZ) {
    // 90° about y turns the camera's −z to world −x and its +x (right) to world −z.
    Camera camera =
        Camera::from_orientation({0, 0, 0}, Quaternion::from_axis_angle({0, 1, 0}, pi / 2));
    camera.fov_y = pi / 2;
    camera.near = 1;
    camera.far = 10;
    EXPECT_LE(max_abs_diff(ndc(camera, 1, Transform{}, {-2, 0, 0}), glm::vec3(0, 0, 1 / 9.0f)),
              1e-6f);
    EXPECT_LE(
        max_abs_diff(ndc(camera, 1, Transform{}, {-2, 1, -1}), glm::vec3(0.5f, 0.5f, 1 / 9.0f)),
        1e-6f);
}

TEST(Camera, OrthographicPointLandsAtAnalyticSpot) {
    Camera camera = Camera::look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    camera.projection = Projection::orthographic;
    camera.ortho_height = 4; // y in [−2, 2]; aspect 2 gives x in [−4, 4]
    camera.near = 1;
    camera.far = 11;
    Transform object;
    object.position = {1, 0, 1};
    object.scale = {2, 2, 2};
    // Object (0.5, 0.5, −0.5) → world (2, 1, 0) → camera (2, 1, −5): depth 5.
    // x = 2/4, y = 1/2, z = 2(d − n)/(f − n) − 1 = 2·4/10 − 1 = −0.2; no perspective divide.
    const glm::vec4 clip =
        camera.clip_from_world(2) * object.world_from_object() * glm::vec4(0.5f, 0.5f, -0.5f, 1);
    EXPECT_EQ(clip.w, 1.0f);
    EXPECT_LE(max_abs_diff(glm::vec3(clip), glm::vec3(0.5f, 0.5f, -0.2f)), 1e-6f);
}

TEST(Camera, LookAtViewMatrixEqualsGlmLookAt) {
    RandomCases random(50);
    float worst_exact = 0, worst_from_orientation = 0;
    for (int i = 0; i < test::random_cases; ++i) {
        const glm::vec3 eye = random.vec3(-10, 10), target = random.vec3(-10, 10);
        const glm::vec3 up = random.axis();
        const glm::vec3 view = glm::normalize(target - eye);
        if (glm::length(target - eye) < 0.1f ||
            glm::length(glm::cross(view, glm::normalize(up))) < 0.1f)
            continue;
        const Camera camera = Camera::look_at(eye, target, up);
        const glm::mat4 expected = glm::lookAt(eye, target, up);
        worst_exact = std::max(worst_exact, max_abs_diff(camera.camera_from_world(), expected));
        // The orientation look_at stores is the same rotation, so a camera rebuilt from it agrees.
        const Camera rebuilt = Camera::from_orientation(eye, camera.orientation);
        worst_from_orientation =
            std::max(worst_from_orientation, max_abs_diff(rebuilt.camera_from_world(), expected) /
                                                 std::max(1.0f, glm::length(eye)));
    }
    EXPECT_EQ(worst_exact, 0.0f);
    EXPECT_LE(worst_from_orientation, test::glm_tolerance);
}

TEST(Camera, LookAtThrowsWhenEyeEqualsTarget) {
    EXPECT_THROW(Camera::look_at({1, 2, 3}, {1, 2, 3}, {0, 1, 0}), std::invalid_argument);
}

TEST(Camera, LookAtThrowsWhenUpIsParallelToView) {
    EXPECT_THROW(Camera::look_at({0, 5, 0}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
    EXPECT_THROW(Camera::look_at({0, -5, 0}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
    EXPECT_THROW(Camera::look_at({1, 1, 1}, {3, 3, 3}, {2, 2, 2}), std::invalid_argument);
    EXPECT_THROW(Camera::look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 0}), std::invalid_argument);
    EXPECT_NO_THROW(Camera::look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}));
}

TEST(Camera, LookAtThrowsForNonFiniteInput) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(Camera::look_at({nan, 0, 5}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
    EXPECT_THROW(Camera::look_at({0, 0, 5}, {0, 0, 0}, {0, nan, 0}), std::invalid_argument);
}

} // namespace
} // namespace brougham
