// Exercise 1's checks (ctest -L exercise-1): student::rotation_matrix against brougham's own
// Quaternion::to_mat3 on random rotations, exact values where the answer is exact, and the
// tutorial's two sign errata by name. Entries are compared within 1e-6: the two ways of
// writing the diagonal (1 − 2y² − 2z², or w² + x² − y² − z²) differ by rounding alone, a few
// 1e-8 for a unit quaternion.

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "check_support.hpp"
#include "rotation_matrix.hpp"

namespace {

using brougham::Quaternion;
using exercise::max_abs_diff;
using exercise::text;

constexpr float tolerance = 1e-6f;

// Uniformly random rotations: four normal variates, normalized (w of either sign).
class RandomRotations {
public:
    explicit RandomRotations(unsigned seed)
        : engine_(seed) {}
    Quaternion next() {
        std::normal_distribution<float> n(0, 1);
        for (;;) {
            const Quaternion q{n(engine_), n(engine_), n(engine_), n(engine_)};
            if (q.norm2() > 1e-4f) return q.normalized();
        }
    }

private:
    std::mt19937 engine_;
};

// A general rotation: w, x, y and z all non-zero, so wx ≠ 0.
const Quaternion general = Quaternion{0.8f, 0.3f, -0.4f, 0.35f}.normalized();

void expect_matrix(const Quaternion& q, const glm::mat3& expected, float within) {
    const glm::mat3 m = student::rotation_matrix(q);
    EXPECT_LE(max_abs_diff(m, expected), within)
        << "q = (" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << ")\nyours:\n"
        << text(m) << "\nexpected:\n"
        << text(expected);
}

TEST(Exercise1, TheIdentityIsTheIdentityMatrix) {
    expect_matrix(Quaternion::identity(), glm::mat3(1.0f), 0.0f);
}

TEST(Exercise1, HalfTurnsAboutEachAxisAreExact) {
    // (0, 1, 0, 0) is 180° about x: y → −y, z → −z. Likewise about y and z.
    expect_matrix({0, 1, 0, 0}, glm::mat3(glm::vec3(1, 0, 0), {0, -1, 0}, {0, 0, -1}), 0.0f);
    expect_matrix({0, 0, 1, 0}, glm::mat3(glm::vec3(-1, 0, 0), {0, 1, 0}, {0, 0, -1}), 0.0f);
    expect_matrix({0, 0, 0, 1}, glm::mat3(glm::vec3(-1, 0, 0), {0, -1, 0}, {0, 0, 1}), 0.0f);
}

// The tutorial's matrix sends y to −z under +90° about +x: it turns the wrong way.
TEST(Exercise1, AQuarterTurnAboutPlusXSendsYToPlusZ) {
    const Quaternion q = Quaternion::from_axis_angle({1, 0, 0}, 1.57079637f);
    const glm::vec3 y = student::rotation_matrix(q) * glm::vec3(0, 1, 0);
    EXPECT_LE(std::fabs(y.x), tolerance) << text(y);
    EXPECT_LE(std::fabs(y.y), tolerance) << text(y);
    EXPECT_NEAR(y.z, 1.0f, tolerance) << text(y) << " (the tutorial's matrix gives (0, 0, -1))";
}

// The tutorial prints row 2, column 3 as 2yz + 2wx; the rotation needs 2yz − 2wx.
TEST(Exercise1, TutorialErratumRow2Column3Is2yzMinus2wx) {
    const Quaternion& q = general;
    const float entry = student::rotation_matrix(q)[2][1]; // m[column][row], 0-based
    EXPECT_NEAR(entry, 2 * q.y * q.z - 2 * q.w * q.x, tolerance)
        << "row 2, column 3; the tutorial's 2yz + 2wx is " << 2 * q.y * q.z + 2 * q.w * q.x;
}

// The tutorial prints row 3, column 2 as 2yz − 2wx; the rotation needs 2yz + 2wx.
TEST(Exercise1, TutorialErratumRow3Column2Is2yzPlus2wx) {
    const Quaternion& q = general;
    const float entry = student::rotation_matrix(q)[1][2];
    EXPECT_NEAR(entry, 2 * q.y * q.z + 2 * q.w * q.x, tolerance)
        << "row 3, column 2; the tutorial's 2yz − 2wx is " << 2 * q.y * q.z - 2 * q.w * q.x;
}

// GLM's m[c][r] is column c, row r: a matrix filled as m[row][column] is the transpose, the
// inverse rotation.
TEST(Exercise1, StoredColumnMajorAsGlmReadsIt) {
    const Quaternion& q = general;
    const glm::mat3 m = student::rotation_matrix(q);
    EXPECT_NEAR(m[1][0], 2 * q.x * q.y - 2 * q.w * q.z, tolerance) << "row 1, column 2\n"
                                                                   << text(m);
    EXPECT_NEAR(m[0][1], 2 * q.x * q.y + 2 * q.w * q.z, tolerance) << "row 2, column 1\n"
                                                                   << text(m);
}

TEST(Exercise1, MatchesBroughamOnTenThousandRandomRotations) {
    RandomRotations random(1);
    float worst = 0;
    for (int i = 0; i < exercise::random_cases; ++i) {
        const Quaternion q = random.next();
        const float d = max_abs_diff(student::rotation_matrix(q), q.to_mat3());
        worst = std::max(worst, d);
        if (d > tolerance) {
            expect_matrix(q, q.to_mat3(), tolerance); // reports the first one
            return;
        }
    }
    RecordProperty("largest_difference", std::to_string(worst));
}

TEST(Exercise1, QAndMinusQAreTheSameRotation) {
    RandomRotations random(2);
    for (int i = 0; i < 1000; ++i) {
        const Quaternion q = random.next();
        const Quaternion minus{-q.w, -q.x, -q.y, -q.z};
        ASSERT_LE(max_abs_diff(student::rotation_matrix(minus), student::rotation_matrix(q)),
                  tolerance)
            << "q and -q give different matrices";
    }
}

// Orthonormal with determinant +1: a rotation, not a reflection or a shear.
TEST(Exercise1, EveryMatrixIsARotation) {
    RandomRotations random(3);
    for (int i = 0; i < 1000; ++i) {
        const glm::mat3 m = student::rotation_matrix(random.next());
        ASSERT_LE(max_abs_diff(m * glm::transpose(m), glm::mat3(1.0f)), 1e-5f)
            << "M · Mᵀ is not I:\n"
            << text(m);
        ASSERT_NEAR(glm::determinant(m), 1.0f, 1e-5f) << text(m);
    }
}

TEST(Exercise1, RotatesVectorsAsTheQuaternionDoes) {
    RandomRotations random(4);
    exercise::Random vectors(5);
    for (int i = 0; i < 1000; ++i) {
        const Quaternion q = random.next();
        const glm::vec3 v = vectors.vec3(-2, 2);
        const glm::vec3 mine = student::rotation_matrix(q) * v, theirs = q.rotate(v);
        ASSERT_LE(glm::length(mine - theirs), 1e-5f)
            << "M · v = " << text(mine) << " but q v q* = " << text(theirs);
    }
}

// The matrix of a product is the product of the matrices, in the same order.
TEST(Exercise1, TheMatrixOfAProductIsTheProductOfTheMatrices) {
    RandomRotations random(6);
    for (int i = 0; i < 1000; ++i) {
        const Quaternion a = random.next(), b = random.next();
        ASSERT_LE(max_abs_diff(student::rotation_matrix(a * b),
                               student::rotation_matrix(a) * student::rotation_matrix(b)),
                  1e-5f);
    }
}

} // namespace
