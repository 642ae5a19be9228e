// What the tutorial gets right (its product, norm, normalization, axis/angle and composition
// rule), and the library's correct matrix, each checked against GLM on seeded random cases.
// The tutorial is "Using Quaternion to Perform 3D rotations" by confuted, cprogramming.com,
// https://www.cprogramming.com/tutorial/3d/quaternions.html. Its formulas, as it prints them:
//   q = w + xi + yj + zk, stored as (w, x, y, z); the identity is (1, 0, 0, 0);
//   (Q1 * Q2).w = w1 w2 − x1 x2 − y1 y2 − z1 z2
//   (Q1 * Q2).x = w1 x2 + x1 w2 + y1 z2 − z1 y2
//   (Q1 * Q2).y = w1 y2 − x1 z2 + y1 w2 + z1 x2
//   (Q1 * Q2).z = w1 z2 + x1 y2 − y1 x2 + z1 w2,   and Q1 * Q2 ≠ Q2 * Q1;
//   magnitude = sqrt(w² + x² + y² + z²), and normalizing divides each component by it; to test
//   whether that is needed, compare w² + x² + y² + z² with 1 within a tolerance (no sqrt);
//   from a unit axis and an angle: w = cos(angle/2), (x, y, z) = axis · sin(angle/2);
//   total = local_rotation * total ("multiplication order matters on this line").
// Its errata are in tutorial_errata_test.cpp.

#include "brougham/math/quaternion.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "support/quaternion_oracle.hpp"

namespace brougham {
namespace {

using test::from_glm;
using test::glm_tolerance;
using test::max_abs_diff;
using test::random_cases;
using test::RandomCases;
using test::to_glm;

constexpr float pi = std::numbers::pi_v<float>;

TEST(TutorialGetsRight, IdentityIsOneZeroZeroZero) {
    const Quaternion q;
    EXPECT_EQ(q, (Quaternion{1, 0, 0, 0}));
    EXPECT_EQ(Quaternion::identity(), q);
    EXPECT_EQ(q.to_mat3(), glm::mat3(1.0f));
}

TEST(TutorialGetsRight, ProductFormulas) {
    RandomCases random(1);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const Quaternion a = random.quaternion(), b = random.quaternion();
        worst = std::max(worst, max_abs_diff(a * b, from_glm(to_glm(a) * to_glm(b))));
    }
    RecordProperty("max_abs_error", std::to_string(worst));
    EXPECT_LE(worst, glm_tolerance);
}

// Hamilton's rule i² = j² = k² = ijk = −1, from which the product formulas follow.
TEST(TutorialGetsRight, HamiltonRulesFollowFromTheProduct) {
    const Quaternion one{1, 0, 0, 0}, minus_one{-1, 0, 0, 0};
    const Quaternion i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
    const Quaternion minus_k{0, 0, 0, -1};
    EXPECT_EQ(i * i, minus_one);
    EXPECT_EQ(j * j, minus_one);
    EXPECT_EQ(k * k, minus_one);
    EXPECT_EQ(i * j * k, minus_one);
    EXPECT_EQ(i * j, k);
    EXPECT_EQ(j * i, minus_k);
    EXPECT_EQ(j * k, i);
    EXPECT_EQ(k * i, j);
    EXPECT_EQ(one * i, i);
}

TEST(TutorialGetsRight, ProductIsNotCommutative) {
    const Quaternion about_x = Quaternion::from_axis_angle({1, 0, 0}, pi / 2);
    const Quaternion about_y = Quaternion::from_axis_angle({0, 1, 0}, pi / 2);
    const Quaternion xy = about_x * about_y, yx = about_y * about_x;
    EXPECT_GT(max_abs_diff(xy, yx), 0.5f);
    // Not merely a sign (q and −q would be one rotation): the rotations differ.
    EXPECT_GT(max_abs_diff(xy.rotate({0, 0, 1}), yx.rotate({0, 0, 1})), 0.5f);
}

TEST(TutorialGetsRight, NormIsSumOfSquares) {
    const Quaternion q{1, 2, 3, 4};
    EXPECT_EQ(q.norm2(), 30.0f);
    // |q|² is also q q*, a real number.
    const Quaternion qqc = q * q.conjugate();
    EXPECT_EQ(qqc, (Quaternion{30, 0, 0, 0}));
}

TEST(TutorialGetsRight, NormalizationDividesByMagnitude) {
    const Quaternion q = Quaternion{1, 2, 3, 4}.normalized();
    const float m = std::sqrt(30.0f);
    EXPECT_FLOAT_EQ(q.w, 1 / m);
    EXPECT_FLOAT_EQ(q.x, 2 / m);
    EXPECT_FLOAT_EQ(q.y, 3 / m);
    EXPECT_FLOAT_EQ(q.z, 4 / m);
    EXPECT_NEAR(q.norm2(), 1.0f, 1e-6f);
}

// The tutorial's trick: compare |q|² with 1 and take the square root only outside the
// tolerance.
TEST(TutorialGetsRight, SquaredMagnitudeToleranceCheck) {
    Quaternion within{1.000004f, 0, 0, 0}; // norm2 ≈ 1 + 8e-6
    EXPECT_FALSE(within.renormalize_if_needed(1e-5f));
    EXPECT_EQ(within.w, 1.000004f); // untouched

    RandomCases random(2);
    for (int i = 0; i < random_cases; ++i) {
        Quaternion q = random.quaternion();
        if (std::fabs(q.norm2() - 1) <= 1e-3f) continue;
        ASSERT_TRUE(q.renormalize_if_needed(1e-3f));
        ASSERT_LE(std::fabs(q.norm2() - 1), 1e-6f) << i;
    }
}

TEST(TutorialGetsRight, AxisAngleFormula) {
    RandomCases random(3);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const glm::vec3 axis = random.axis(); // not unit: from_axis_angle normalizes it
        const float angle = random.uniform(-2 * pi, 2 * pi);
        const Quaternion q = Quaternion::from_axis_angle(axis, angle);
        const glm::quat g = glm::angleAxis(angle, glm::normalize(axis));
        worst = std::max(worst, max_abs_diff(q, from_glm(g)));
    }
    EXPECT_LE(worst, glm_tolerance);
}

TEST(TutorialGetsRight, AxisMustNotBeZeroOrNonFinite) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_THROW(Quaternion::from_axis_angle({0, 0, 0}, 1), std::invalid_argument);
    EXPECT_THROW(Quaternion::from_axis_angle({nan, 0, 0}, 1), std::invalid_argument);
    EXPECT_THROW(Quaternion::from_axis_angle({0, inf, 0}, 1), std::invalid_argument);
    EXPECT_THROW(Quaternion::from_axis_angle({0, 1, 0}, nan), std::invalid_argument);
    // Any non-zero finite length is fine, even one whose square under- or overflows a float.
    EXPECT_NEAR(Quaternion::from_axis_angle({0, 1e-30f, 0}, pi).y, 1.0f, 1e-6f);
    EXPECT_NEAR(Quaternion::from_axis_angle({3e30f, 0, 4e30f}, pi).z, 0.8f, 1e-6f);
}

// `total = local * total` applies local after total, about the world axes; `total * local`
// applies it first, about the object's own axes.
TEST(TutorialGetsRight, CompositionOrderLocalTimesTotal) {
    const Quaternion yaw = Quaternion::from_axis_angle({0, 1, 0}, pi / 2);
    const Quaternion pitch = Quaternion::from_axis_angle({1, 0, 0}, pi / 2);
    Quaternion total = yaw;
    total = pitch * total; // then pitch about the world x axis
    const glm::vec3 v{1, 0, 0};
    // yaw takes x to −z; pitch about the world x axis then takes −z to +y.
    EXPECT_LE(max_abs_diff(total.rotate(v), pitch.rotate(yaw.rotate(v))), 1e-6f);
    EXPECT_LE(max_abs_diff(total.rotate(v), glm::vec3(0, 1, 0)), 1e-6f);
    // The other order pitches first (x stays x), then yaws: x ends at −z.
    EXPECT_LE(max_abs_diff((yaw * pitch).rotate(v), glm::vec3(0, 0, -1)), 1e-6f);
    EXPECT_LE(max_abs_diff(total.to_mat3(), pitch.to_mat3() * yaw.to_mat3()), 1e-6f);
}

TEST(CorrectMatrix, MatchesGlmMat4Cast) {
    RandomCases random(4);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const Quaternion q = random.unit_quaternion();
        worst = std::max(worst, max_abs_diff(q.to_mat4(), glm::mat4_cast(to_glm(q))));
    }
    EXPECT_LE(worst, glm_tolerance);
}

TEST(CorrectMatrix, IsOrthonormalWithDeterminantOne) {
    RandomCases random(5);
    double worst_orthogonality = 0, worst_det = 0;
    for (int i = 0; i < random_cases; ++i) {
        const glm::mat3 m = random.unit_quaternion().to_mat3();
        worst_orthogonality = std::max(worst_orthogonality, test::orthogonality_error(m));
        worst_det = std::max(worst_det, std::fabs(double(glm::determinant(m)) - 1.0));
    }
    EXPECT_LE(worst_orthogonality, 1e-5);
    EXPECT_LE(worst_det, 1e-5);
}

TEST(CorrectMatrix, QAndMinusQGiveOneMatrix) {
    RandomCases random(6);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const Quaternion q = random.unit_quaternion();
        const Quaternion minus_q{-q.w, -q.x, -q.y, -q.z};
        worst = std::max(worst, max_abs_diff(q.to_mat3(), minus_q.to_mat3()));
    }
    EXPECT_EQ(worst, 0.0f); // every entry is a product of two components: signs cancel exactly
}

TEST(CorrectMatrix, RotateEqualsMatrixTimesVector) {
    RandomCases random(7);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const Quaternion q = random.unit_quaternion();
        const glm::vec3 v = random.vec3(-10, 10);
        worst = std::max(worst, max_abs_diff(q.rotate(v), q.to_mat3() * v) / 10);
    }
    EXPECT_LE(worst, glm_tolerance);
}

TEST(CorrectMatrix, RotateMatchesGlmQuatTimesVector) {
    RandomCases random(8);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const Quaternion q = random.unit_quaternion();
        const glm::vec3 v = random.vec3();
        worst = std::max(worst, max_abs_diff(q.rotate(v), to_glm(q) * v));
    }
    EXPECT_LE(worst, glm_tolerance);
}

TEST(CorrectMatrix, ToMat4IsRotationPlusHomogeneousOne) {
    const Quaternion q = Quaternion::from_axis_angle({1, 2, 3}, 0.7f);
    const glm::mat4 m = q.to_mat4();
    EXPECT_EQ(glm::mat3(m), q.to_mat3());
    EXPECT_EQ(m[3], glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(glm::vec4(m[0][3], m[1][3], m[2][3], m[3][3]), glm::vec4(0, 0, 0, 1));
}

TEST(QuaternionInverse, ConjugateUndoesAUnitRotation) {
    RandomCases random(9);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const Quaternion q = random.unit_quaternion();
        const Quaternion r = random.quaternion();
        worst = std::max(worst, max_abs_diff(q * q.conjugate(), Quaternion::identity()));
        if (r.norm2() > 0.1f)
            worst = std::max(worst, max_abs_diff(r * r.inverse(), Quaternion::identity()));
    }
    EXPECT_LE(worst, glm_tolerance);
}

TEST(QuaternionAxisAngle, RoundTrips) {
    RandomCases random(10);
    float worst = 0;
    for (int i = 0; i < random_cases; ++i) {
        const glm::vec3 axis = glm::normalize(random.axis());
        const float angle = random.uniform(0.01f, pi - 0.01f);
        const Quaternion q = Quaternion::from_axis_angle(axis, angle);
        worst = std::max(worst, std::fabs(q.angle() - angle));
        worst = std::max(worst, max_abs_diff(q.axis(), axis));
        const Quaternion minus_q{-q.w, -q.x, -q.y, -q.z}; // the same rotation, the same answer
        worst = std::max(worst, max_abs_diff(minus_q.axis(), axis));
    }
    EXPECT_LE(worst, 1e-5f); // atan2, not acos(w), keeps the angle accurate near 0 and π
    EXPECT_EQ(Quaternion::identity().angle(), 0.0f);
    EXPECT_EQ(Quaternion::identity().axis(), glm::vec3(1, 0, 0));
}

} // namespace
} // namespace brougham
