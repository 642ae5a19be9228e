// What the tutorial gets wrong, each erratum shown failing in the tutorial's own terms and the
// library's answer shown right. The tutorial is "Using Quaternion to Perform 3D rotations" by
// confuted, cprogramming.com, https://www.cprogramming.com/tutorial/3d/quaternions.html
// (docs/quaternions.md goes through it point by point). Its errata, and the tests below:
//   - its rotation matrix, printed as
//         | w²+x²−y²−z²   2xy−2wz       2xz+2wy     |
//         | 2xy+2wz       w²−x²+y²−z²   2yz+2wx     |
//         | 2xz−2wy       2yz−2wx       w²−x²−y²+z² |
//     (with 1 − 2y² − 2z², 1 − 2x² − 2z², 1 − 2x² − 2y² on the diagonal in its unit form), has
//     the two yz terms' signs swapped: row 2, column 3 must be 2yz − 2wx and row 3, column 2
//     2yz + 2wx (RotationMatrixYZSigns, RotationMatrixErrorHidesWhenWXIsZero,
//     RotationMatrixTurnsXTheWrongWay);
//   - "i = j = k = √−1": they are three different square roots of −1, with
//     i² = j² = k² = ijk = −1 (ImaginaryUnitsAreNotAllTheSameSquareRootOfMinusOne);
//   - w "represents the amount of rotation": w is cos(θ/2) (WIsCosHalfAngleNotTheAngle);
//   - a product of unit quaternions is unit, "You won't need to normalize it": true in exact
//     arithmetic only (UnitProductsNeverNeedNormalizing); its own squared-magnitude check is the
//     fix (SquaredMagnitudeCheckKeepsAMillionStepsAccurate).
// SLERP, which it leaves for later, is in slerp_test.cpp.

#include "brougham/math/quaternion.hpp"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>

#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "support/quaternion_oracle.hpp"

namespace brougham {
namespace {

using test::max_abs_diff;
using test::orthogonality_error;
using test::RandomCases;
using test::to_glm;

constexpr float pi = std::numbers::pi_v<float>;

// The tutorial's matrix exactly as printed (its first, un-optimized form), row by row. It lives
// here, not in the library, because it is wrong: rows 2 and 3 carry 2yz + 2wx and 2yz − 2wx
// where the correct matrix has 2yz − 2wx and 2yz + 2wx.
glm::mat3 tutorial_matrix(const Quaternion& q) {
    const float w = q.w, x = q.x, y = q.y, z = q.z;
    const float rows[3][3] = {
        {w * w + x * x - y * y - z * z, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y},
        {2 * x * y + 2 * w * z, w * w - x * x + y * y - z * z, 2 * y * z + 2 * w * x},
        {2 * x * z - 2 * w * y, 2 * y * z - 2 * w * x, w * w - x * x - y * y + z * z},
    };
    glm::mat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c]; // GLM is column-major: m[col][row]
    return m;
}

// A fixed general rotation: wx ≠ 0 and all components non-zero.
const Quaternion general = Quaternion{0.8f, 0.3f, -0.4f, 0.35f}.normalized();

TEST(TutorialGetsWrong, RotationMatrixYZSigns) {
    const glm::mat3 wrong = tutorial_matrix(general);
    const double error = orthogonality_error(wrong);
    std::printf("tutorial matrix of (%.4f, %.4f, %.4f, %.4f): |M·Mᵀ − I| = %.4f\n", general.w,
                general.x, general.y, general.z, error);
    EXPECT_GT(error, 0.1); // not a rotation at all
    EXPECT_LE(orthogonality_error(general.to_mat3()), 1e-6);

    // The two entries are exactly the ones swapped: everything else agrees.
    const glm::mat3 right = general.to_mat3();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const bool swapped = (r == 1 && c == 2) || (r == 2 && c == 1);
            const float expected = swapped ? right[r][c] : right[c][r]; // transpose of the yz pair
            EXPECT_NEAR(wrong[c][r], expected, 1e-6f) << "row " << r + 1 << " column " << c + 1;
        }
}

// The matrix is right when wx = 0 (no x component, e.g. rotations about y or z), which is how
// the error hides; for random rotations |M·Mᵀ − I| reaches about 2.2.
TEST(TutorialGetsWrong, RotationMatrixErrorHidesWhenWXIsZero) {
    const Quaternion about_y = Quaternion::from_axis_angle({0, 1, 0}, 0.9f);
    const Quaternion about_z = Quaternion::from_axis_angle({0, 0, 1}, -1.3f);
    EXPECT_LE(max_abs_diff(tutorial_matrix(about_y), about_y.to_mat3()), 1e-6f);
    EXPECT_LE(max_abs_diff(tutorial_matrix(about_z), about_z.to_mat3()), 1e-6f);

    RandomCases random(20);
    double worst = 0;
    for (int i = 0; i < test::random_cases; ++i)
        worst = std::max(worst, orthogonality_error(tutorial_matrix(random.unit_quaternion())));
    std::printf("largest |M·Mᵀ − I| of the tutorial matrix over %d random rotations: %.4f\n",
                test::random_cases, worst);
    EXPECT_GT(worst, 2.0);
    EXPECT_LT(worst, 2.4);
}

TEST(TutorialGetsWrong, RotationMatrixTurnsXTheWrongWay) {
    // +90° about +x is counter-clockwise seen from +x (right-handed): y goes to +z.
    const Quaternion q = Quaternion::from_axis_angle({1, 0, 0}, pi / 2);
    const glm::vec3 y{0, 1, 0};
    EXPECT_LE(max_abs_diff(q.to_mat3() * y, glm::vec3(0, 0, 1)), 1e-6f);
    EXPECT_LE(max_abs_diff(glm::mat3_cast(to_glm(q)) * y, glm::vec3(0, 0, 1)), 1e-6f);
    // The tutorial's matrix sends y to −z: it is the rotation by −90°.
    EXPECT_LE(max_abs_diff(tutorial_matrix(q) * y, glm::vec3(0, 0, -1)), 1e-6f);
    const Quaternion backwards = Quaternion::from_axis_angle({1, 0, 0}, -pi / 2);
    EXPECT_LE(max_abs_diff(tutorial_matrix(q), backwards.to_mat3()), 1e-6f);
    // About x alone it is still orthogonal (a rotation, the inverse one), so only the direction
    // gives it away; about other axes with wx ≠ 0 it is no rotation at all (RotationMatrixYZSigns).
    for (float degrees : {10.0f, 45.0f, 90.0f, 135.0f}) {
        const Quaternion about_x = Quaternion::from_axis_angle({1, 0, 0}, degrees * pi / 180);
        EXPECT_LE(orthogonality_error(tutorial_matrix(about_x)), 1e-6) << degrees;
    }
}

// "i = j = k = √−1" would make them one number, and then ij = ji. Hamilton's rule is
// i² = j² = k² = ijk = −1, so ij = k but ji = −k.
TEST(TutorialGetsWrong, ImaginaryUnitsAreNotAllTheSameSquareRootOfMinusOne) {
    const Quaternion i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
    const Quaternion minus_one{-1, 0, 0, 0};
    EXPECT_EQ(i * i, minus_one); // each is *a* square root of −1...
    EXPECT_EQ(j * j, minus_one);
    EXPECT_EQ(k * k, minus_one);
    EXPECT_NE(i, j); // ...but they are different ones
    EXPECT_EQ(i * j, k);
    EXPECT_EQ(j * i, (Quaternion{0, 0, 0, -1}));
    EXPECT_EQ(i * j * k, minus_one);
}

// "w is the amount of rotation": w = cos(θ/2), and q and −q are the same rotation although their
// w differ in sign.
TEST(TutorialGetsWrong, WIsCosHalfAngleNotTheAngle) {
    for (float degrees : {0.0f, 30.0f, 90.0f, 180.0f, 270.0f, 360.0f}) {
        const float theta = degrees * pi / 180;
        const Quaternion q = Quaternion::from_axis_angle({0, 0, 1}, theta);
        EXPECT_NEAR(q.w, std::cos(theta / 2), 1e-6f) << degrees;
    }
    // 90° has w ≈ 0.7071, not 90 nor π/2.
    EXPECT_NEAR(Quaternion::from_axis_angle({0, 0, 1}, pi / 2).w, std::sqrt(0.5f), 1e-6f);
    // 360° has w = −1 yet is no rotation: q and −q are one rotation.
    const Quaternion full = Quaternion::from_axis_angle({0, 0, 1}, 2 * pi);
    EXPECT_NEAR(full.w, -1.0f, 1e-6f);
    EXPECT_LE(max_abs_diff(full.to_mat3(), glm::mat3(1.0f)), 1e-6f);
    const Quaternion q = Quaternion::from_axis_angle({1, 2, 3}, 1.0f);
    EXPECT_EQ(q.to_mat3(), (Quaternion{-q.w, -q.x, -q.y, -q.z}).to_mat3());
}

// "The product of unit quaternions is unit, so you never normalize" holds in exact arithmetic
// only. In floats a `total` updated every frame drifts off the unit sphere.
TEST(TutorialGetsWrong, UnitProductsNeverNeedNormalizing) {
    const Quaternion local = Quaternion::from_axis_angle({0.3f, -0.5f, 0.8f}, pi / 180);
    Quaternion total;
    float worst = 0;
    for (int step = 0; step < 1'000'000; ++step) {
        total = local * total;
        worst = std::max(worst, std::fabs(total.norm2() - 1));
    }
    std::printf("without renormalization, |norm2 − 1| reaches %.3g after 10^6 steps\n", worst);
    EXPECT_GT(worst, 1e-5f);
}

// The tutorial's own squared-magnitude check is the fix: one million `total = local * total`
// steps of 1° stay on the unit sphere and on the right angle.
TEST(TutorialGetsRight, SquaredMagnitudeCheckKeepsAMillionStepsAccurate) {
    constexpr int steps = 1'000'000;
    constexpr float tolerance = 1e-5f;
    const glm::vec3 axis{0.3f, -0.5f, 0.8f};
    const Quaternion local = Quaternion::from_axis_angle(axis, pi / 180);
    Quaternion total;
    float worst_norm = 0;
    int renormalizations = 0;
    for (int step = 0; step < steps; ++step) {
        total = local * total;
        renormalizations += total.renormalize_if_needed(tolerance);
        worst_norm = std::max(worst_norm, std::fabs(total.norm2() - 1));
    }
    EXPECT_LE(worst_norm, tolerance);

    // Expected: 10^6 times the float step's own angle about the float step's own axis, in
    // double (the float step is not exactly 1°; that is not the error being measured).
    const double s = std::sqrt(double(local.x) * local.x + double(local.y) * local.y +
                               double(local.z) * local.z);
    const double step_angle = 2 * std::atan2(s, double(local.w));
    const double half = 0.5 * std::fmod(steps * step_angle, 4 * std::numbers::pi);
    const double ew = std::cos(half), ex = local.x / s * std::sin(half),
                 ey = local.y / s * std::sin(half), ez = local.z / s * std::sin(half);
    // The rotation from expected to actual, total · expected⁻¹; its angle is the error.
    const double tw = total.w, tx = total.x, ty = total.y, tz = total.z;
    const double dw = tw * ew + tx * ex + ty * ey + tz * ez;
    const double dx = -tw * ex + tx * ew - ty * ez + tz * ey;
    const double dy = -tw * ey + tx * ez + ty * ew - tz * ex;
    const double dz = -tw * ez - tx * ey + ty * ex + tz * ew;
    const double angle_error =
        2 * std::atan2(std::sqrt(dx * dx + dy * dy + dz * dz), std::fabs(dw));
    std::printf("%d steps of 1 degree: %d renormalizations, max |norm2 - 1| = %.3g, "
                "accumulated angle error = %.3g rad\n",
                steps, renormalizations, worst_norm, angle_error);
    EXPECT_LE(angle_error, 1e-3);
}

} // namespace
} // namespace brougham
