// Euler angles (extrinsic, in the order named) to quaternions, checked against GLM's Euler
// matrices, whose letters read the other way (intrinsic): our XYZ is glm::eulerAngleZYX.

#include "brougham/math/euler.hpp"

#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>

#define GLM_ENABLE_EXPERIMENTAL // glm/gtx/euler_angles.hpp is an experimental extension
#include <glm/gtx/euler_angles.hpp>
#include <gtest/gtest.h>

#include "support/quaternion_oracle.hpp"

namespace brougham {
namespace {

using test::max_abs_diff;

constexpr float pi = std::numbers::pi_v<float>;

// GLM's eulerAngleABC(a, b, c) = R_A(a) · R_B(b) · R_C(c): C applied first, about world axes.
glm::mat3 glm_euler(glm::vec3 r, EulerOrder order) {
    switch (order) {
    case EulerOrder::XYZ:
        return glm::mat3(glm::eulerAngleZYX(r.z, r.y, r.x));
    case EulerOrder::XZY:
        return glm::mat3(glm::eulerAngleYZX(r.y, r.z, r.x));
    case EulerOrder::YXZ:
        return glm::mat3(glm::eulerAngleZXY(r.z, r.x, r.y));
    case EulerOrder::YZX:
        return glm::mat3(glm::eulerAngleXZY(r.x, r.z, r.y));
    case EulerOrder::ZXY:
        return glm::mat3(glm::eulerAngleYXZ(r.y, r.x, r.z));
    case EulerOrder::ZYX:
        return glm::mat3(glm::eulerAngleXYZ(r.x, r.y, r.z));
    }
    return glm::mat3(1);
}

TEST(Euler, MatchesGlmEulerMatricesForEveryOrder) {
    test::RandomCases random(60);
    for (EulerOrder order : {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX,
                             EulerOrder::ZXY, EulerOrder::ZYX}) {
        float worst = 0;
        for (int i = 0; i < test::random_cases; ++i) {
            const glm::vec3 r = random.vec3(-pi, pi);
            worst = std::max(worst, max_abs_diff(quaternion_from_euler(r, order).to_mat3(),
                                                 glm_euler(r, order)));
        }
        EXPECT_LE(worst, test::glm_tolerance) << to_string(order);
    }
}

TEST(Euler, XYZAppliesXFirstAboutWorldAxes) {
    // 90° about X takes +y to +z; then 90° about world Y takes +z to +x.
    const Quaternion q = quaternion_from_euler({pi / 2, pi / 2, 0}, EulerOrder::XYZ);
    EXPECT_LE(max_abs_diff(q.rotate({0, 1, 0}), glm::vec3(1, 0, 0)), 1e-6f);
    // The other way round, +y stays +y under Y, then X takes it to +z.
    const Quaternion r = quaternion_from_euler({pi / 2, pi / 2, 0}, EulerOrder::YXZ);
    EXPECT_LE(max_abs_diff(r.rotate({0, 1, 0}), glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(Euler, SingleAxisIsAxisAngle) {
    const Quaternion q = quaternion_from_euler({0, 0.7f, 0}, EulerOrder::ZXY);
    EXPECT_LE(max_abs_diff(q, Quaternion::from_axis_angle({0, 1, 0}, 0.7f)), 1e-7f);
}

TEST(Euler, ParsesOrdersCaseInsensitively) {
    EXPECT_EQ(parse_euler_order("XYZ"), EulerOrder::XYZ);
    EXPECT_EQ(parse_euler_order("zyx"), EulerOrder::ZYX);
    EXPECT_EQ(parse_euler_order("xZy"), EulerOrder::XZY);
    EXPECT_EQ(parse_euler_order("XYX"), std::nullopt); // proper Euler angles: not supported
    EXPECT_EQ(parse_euler_order("XY"), std::nullopt);
    EXPECT_EQ(parse_euler_order("ABC"), std::nullopt);
    EXPECT_EQ(to_string(EulerOrder::YZX), "YZX");
}

TEST(Euler, RejectsNonFiniteAngles) {
    EXPECT_THROW(
        quaternion_from_euler({0, std::numeric_limits<float>::infinity(), 0}, EulerOrder::XYZ),
        std::invalid_argument);
}

} // namespace
} // namespace brougham
