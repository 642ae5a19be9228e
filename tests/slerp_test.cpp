// SLERP, which the tutorial ("Using Quaternion to Perform 3D rotations", cprogramming.com; see
// quaternion_test.cpp) leaves for later: shortest arc, constant speed, unit results, and a
// normalized lerp where the angle is too small for sin θ to divide by.

#include "brougham/math/quaternion.hpp"

#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "support/quaternion_oracle.hpp"

namespace brougham {
namespace {

using test::from_glm;
using test::max_abs_diff;
using test::RandomCases;
using test::to_glm;

Quaternion negated(const Quaternion& q) {
    return {-q.w, -q.x, -q.y, -q.z};
}

// The rotation angle between two unit quaternions, in double so acos near 1 stays accurate.
double angle_between(const Quaternion& a, const Quaternion& b) {
    const double d = double(a.w) * b.w + double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z;
    return 2 * std::acos(std::min(1.0, std::fabs(d)));
}

// Reference slerp in double along the shortest arc. The float inputs are unit only to about
// 1e-7, so they are normalized first and the angle comes from atan2 (acos of a dot product near
// 1 would turn that 1e-7 into 1e-4 of angle for tiny arcs).
Quaternion slerp_double(const Quaternion& a_in, const Quaternion& b_in, double t) {
    double a[4] = {a_in.w, a_in.x, a_in.y, a_in.z}, b[4] = {b_in.w, b_in.x, b_in.y, b_in.z};
    const auto normalize = [](double(&q)[4]) {
        const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (double& v : q) v /= n;
    };
    normalize(a);
    normalize(b);
    if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0)
        for (double& v : b) v = -v;
    double diff = 0, sum = 0;
    for (int i = 0; i < 4; ++i) {
        diff += (a[i] - b[i]) * (a[i] - b[i]);
        sum += (a[i] + b[i]) * (a[i] + b[i]);
    }
    const double theta = 2 * std::atan2(std::sqrt(diff), std::sqrt(sum));
    double r[4];
    for (int i = 0; i < 4; ++i)
        r[i] = theta == 0 ? a[i]
                          : (std::sin((1 - t) * theta) * a[i] + std::sin(t * theta) * b[i]) /
                                std::sin(theta);
    return {float(r[0]), float(r[1]), float(r[2]), float(r[3])};
}

TEST(TutorialLeavesOut, SlerpMatchesGlm) {
    RandomCases random(30);
    float worst = 0;
    for (int i = 0; i < test::random_cases; ++i) {
        const Quaternion a = random.unit_quaternion(), b = random.unit_quaternion();
        const float t = random.uniform(0, 1);
        worst = std::max(
            worst, max_abs_diff(slerp(a, b, t), from_glm(glm::slerp(to_glm(a), to_glm(b), t))));
    }
    EXPECT_LE(worst, test::glm_tolerance);
}

TEST(TutorialLeavesOut, SlerpTakesTheShortestArc) {
    RandomCases random(31);
    float worst = 0;
    for (int i = 0; i < test::random_cases; ++i) {
        const Quaternion a = random.unit_quaternion(), b = random.unit_quaternion();
        const float t = random.uniform(0, 1);
        // b and −b are one rotation, so they must give one path.
        worst = std::max(worst, max_abs_diff(slerp(a, b, t), slerp(a, negated(b), t)));
    }
    EXPECT_LE(worst, 1e-6f);
    // 0° to 350° about z goes back 10°, not forward 350°: halfway is −5°.
    const Quaternion a = Quaternion::identity();
    const Quaternion b = Quaternion::from_axis_angle({0, 0, 1}, glm::radians(350.0f));
    const Quaternion mid = slerp(a, b, 0.5f);
    const Quaternion minus_5 = Quaternion::from_axis_angle({0, 0, 1}, glm::radians(-5.0f));
    EXPECT_LE(std::min(max_abs_diff(mid, minus_5), max_abs_diff(mid, negated(minus_5))), 1e-6f);
}

TEST(TutorialLeavesOut, SlerpEndpointsAndUnitLength) {
    RandomCases random(32);
    float worst_end = 0, worst_norm = 0;
    for (int i = 0; i < test::random_cases; ++i) {
        const Quaternion a = random.unit_quaternion(), b = random.unit_quaternion();
        const Quaternion b_near = dot(a, b) < 0 ? negated(b) : b;
        worst_end = std::max(worst_end, max_abs_diff(slerp(a, b, 0), a));
        worst_end = std::max(worst_end, max_abs_diff(slerp(a, b, 1), b_near));
        worst_norm = std::max(worst_norm, std::fabs(slerp(a, b, random.uniform(0, 1)).norm2() - 1));
    }
    EXPECT_LE(worst_end, 1e-6f);
    EXPECT_LE(worst_norm, 1e-6f);
}

// Equal steps in t are equal angles (constant angular velocity), unlike a plain lerp.
TEST(TutorialLeavesOut, SlerpHasConstantAngularSpeed) {
    const Quaternion a = Quaternion::from_axis_angle({1, 1, 0}, 0.2f);
    const Quaternion b = Quaternion::from_axis_angle({0, 1, 1}, 2.5f);
    const double total = angle_between(a, b);
    for (int k = 0; k <= 10; ++k) {
        const float t = float(k) / 10;
        EXPECT_NEAR(angle_between(a, slerp(a, b, t)), t * total, 1e-4) << "t = " << t;
    }
}

// Below the threshold sin θ ≈ θ is too small to divide by: a normalized lerp, accurate there.
TEST(TutorialLeavesOut, SlerpOfTinyAnglesIsNormalizedLerp) {
    RandomCases random(33);
    float worst = 0;
    for (int i = 0; i < test::random_cases; ++i) {
        const Quaternion a = random.unit_quaternion();
        const Quaternion nudge =
            Quaternion::from_axis_angle(random.axis(), random.uniform(0, 0.05f));
        const Quaternion b = nudge * a;
        const float t = random.uniform(0, 1);
        const Quaternion r = slerp(a, b, t);
        ASSERT_TRUE(std::isfinite(r.w) && std::isfinite(r.x));
        worst = std::max(worst, max_abs_diff(r, slerp_double(a, b, t)));
    }
    EXPECT_LE(worst, 1e-5f);
    const Quaternion q = Quaternion::from_axis_angle({1, 2, 3}, 0.4f);
    EXPECT_LE(max_abs_diff(slerp(q, q, 0.3f), q), 1e-6f);
}

} // namespace
} // namespace brougham
