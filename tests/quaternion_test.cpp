#include "brougham/quaternion.hpp"

#include <gtest/gtest.h>

using brougham::Quaternion;

TEST(QuaternionHamiltonRules, IJEqualsK) {
    const Quaternion i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
    EXPECT_EQ(i * j, k);
}
