// FloatLanes (raster/float_lanes.hpp) against plain floats: lane i of every operation must have
// the bits of the same operation on lane i's floats, for ordinary values and for the ones where
// a careless SIMD form differs (NaN, ±0, ±∞, subnormals), at both span widths; and the pixel
// centres of a span that the pixel stage forms with them.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/image/image.hpp"
#include "brougham/raster/float_lanes.hpp"
#include "brougham/raster/pixel_stage.hpp"

namespace brougham::raster {
namespace {

std::uint32_t bits_of(float f) {
    return std::bit_cast<std::uint32_t>(f);
}

// Values that random floats rarely hit, then random ones of every magnitude.
std::vector<float> test_values() {
    constexpr float inf = std::numeric_limits<float>::infinity();
    std::vector<float> values = {0.0f,
                                 -0.0f,
                                 1.0f,
                                 -1.0f,
                                 0.5f,
                                 inf,
                                 -inf,
                                 std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::denorm_min(),
                                 -std::numeric_limits<float>::denorm_min(),
                                 std::numeric_limits<float>::min(),
                                 std::numeric_limits<float>::max(),
                                 1e-30f,
                                 3.0f};
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> mantissa(-2.0f, 2.0f);
    std::uniform_int_distribution<int> exponent(-40, 40);
    for (int i = 0; i < 500; ++i) values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
    return values;
}

template <class Width>
class FloatLanesTest : public testing::Test {};
using Widths = testing::Types<std::integral_constant<int, 4>, std::integral_constant<int, 8>>;
TYPED_TEST_SUITE(FloatLanesTest, Widths);

// Runs `check(p, q, lane)` over lanes filled from test_values, pairs shifted against each other
// so every value meets many others.
template <int W, class Check>
void for_lane_pairs(Check&& check) {
    const std::vector<float> values = test_values();
    const std::size_t n = values.size();
    for (std::size_t shift = 0; shift < n; shift += 7)
        for (std::size_t start = 0; start + W <= n; start += W) {
            float p[W], q[W];
            for (int i = 0; i < W; ++i) {
                p[i] = values[start + std::size_t(i)];
                q[i] = values[(start + std::size_t(i) + shift) % n];
            }
            check(p, q);
        }
}

TYPED_TEST(FloatLanesTest, ArithmeticHasTheBitsOfFloatArithmeticInEveryLane) {
    constexpr int W = TypeParam::value;
    using Lanes = FloatLanes<W>;
    for_lane_pairs<W>([](const float(&p)[W], const float(&q)[W]) {
        const Lanes a = Lanes::load(p), b = Lanes::load(q);
        const Lanes sum = a + b, difference = a - b, product = a * b, quotient = a / b,
                    negated = -a, root = sqrt(a), with_scalar = (a * 3.0f - 1.5f) / q[0];
        for (int i = 0; i < W; ++i) {
            ASSERT_EQ(bits_of(sum[i]), bits_of(p[i] + q[i])) << p[i] << " + " << q[i];
            ASSERT_EQ(bits_of(difference[i]), bits_of(p[i] - q[i])) << p[i] << " - " << q[i];
            ASSERT_EQ(bits_of(product[i]), bits_of(p[i] * q[i])) << p[i] << " * " << q[i];
            ASSERT_EQ(bits_of(quotient[i]), bits_of(p[i] / q[i])) << p[i] << " / " << q[i];
            ASSERT_EQ(bits_of(negated[i]), bits_of(-p[i])) << "-" << p[i];
            ASSERT_EQ(bits_of(root[i]), bits_of(std::sqrt(p[i]))) << "sqrt " << p[i];
            ASSERT_EQ(bits_of(with_scalar[i]), bits_of((p[i] * 3.0f - 1.5f) / q[0])) << p[i];
        }
    });
}

TYPED_TEST(FloatLanesTest, ComparisonsAndSelectsAreTheFloatOnesInEveryLane) {
    constexpr int W = TypeParam::value;
    using Lanes = FloatLanes<W>;
    for_lane_pairs<W>([](const float(&p)[W], const float(&q)[W]) {
        const Lanes a = Lanes::load(p), b = Lanes::load(q);
        const std::uint32_t less = (a < b).bits(), greater = (a > b).bits(),
                            at_most = (a <= b).bits(), at_least = (a >= b).bits(),
                            both = ((a < b) & (a > 0.0f)).bits(),
                            either = ((a < b) | (a > 0.0f)).bits(), neither = (!(a < b)).bits();
        // std::max(0.0f, a) and std::min(a, b): the selects the shaders write for them.
        const Lanes max0 = select(0.0f < a, a, 0.0f), min = select(b < a, b, a);
        for (int i = 0; i < W; ++i) {
            const std::uint32_t bit = 1u << i;
            ASSERT_EQ(bool(less & bit), p[i] < q[i]) << p[i] << " < " << q[i];
            ASSERT_EQ(bool(greater & bit), p[i] > q[i]) << p[i] << " > " << q[i];
            ASSERT_EQ(bool(at_most & bit), p[i] <= q[i]) << p[i] << " <= " << q[i];
            ASSERT_EQ(bool(at_least & bit), p[i] >= q[i]) << p[i] << " >= " << q[i];
            ASSERT_EQ(bool(both & bit), p[i] < q[i] && p[i] > 0.0f);
            ASSERT_EQ(bool(either & bit), p[i] < q[i] || p[i] > 0.0f);
            ASSERT_EQ(bool(neither & bit), !(p[i] < q[i]));
            ASSERT_EQ(bits_of(max0[i]), bits_of(std::max(0.0f, p[i]))) << "max(0, " << p[i];
            ASSERT_EQ(bits_of(min[i]), bits_of(std::min(p[i], q[i])))
                << "min(" << p[i] << ", " << q[i];
        }
        ASSERT_EQ((less & ~((1u << W) - 1)), 0u) << "bits past the last lane";
    });
}

TYPED_TEST(FloatLanesTest, LanesAreSetStoredAndBroadcastOneByOne) {
    constexpr int W = TypeParam::value;
    FloatLanes<W> lanes = -0.0f;
    for (int i = 0; i < W; ++i) EXPECT_EQ(bits_of(lanes[i]), bits_of(-0.0f));
    for (int i = 0; i < W; ++i) lanes.set(i, float(i) * 1.5f);
    float stored[W + 1];
    stored[W] = 42.0f;
    lanes.store(stored);
    for (int i = 0; i < W; ++i) EXPECT_EQ(stored[i], float(i) * 1.5f);
    EXPECT_EQ(stored[W], 42.0f) << "store writes W floats, no more";
}

TYPED_TEST(FloatLanesTest, LaneIndexHoldsEachLanesIndex) {
    constexpr int W = TypeParam::value;
    const FloatLanes<W> index = FloatLanes<W>::lane_index();
    for (int i = 0; i < W; ++i) EXPECT_EQ(bits_of(index[i]), bits_of(float(i)));
}

// The span's pixel centres from one broadcast (pixel_stage.hpp) are float(x0 + i) + 0.5f, bit for
// bit, for every span of the widest frame.
TYPED_TEST(FloatLanesTest, SpanCentresAreEachPixelsCentre) {
    constexpr int W = TypeParam::value;
    for (int x0 = 0; x0 < max_image_side; ++x0) {
        const FloatLanes<W> centres = span_centres<W>(x0);
        for (int i = 0; i < W; ++i)
            ASSERT_EQ(bits_of(centres[i]), bits_of(float(x0 + i) + 0.5f)) << x0 << " + " << i;
    }
}

} // namespace
} // namespace brougham::raster
