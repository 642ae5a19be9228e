// Exercise 3's checks (ctest -L exercise-3): student::perspective_correct against brougham's
// own (raster::interpolate_perspective, the textbook form of its planes) on random triangles,
// and the cases whose answer is known exactly. Results are compared within 16 units in the
// last place (ULPs) of the largest |value|: the answer is a weighted mean of the values, and
// any sound order of the same operations lands that close.

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "brougham/raster/reference_hooks.hpp"
#include "check_support.hpp"
#include "perspective_correct.hpp"

namespace {

using Three = std::array<float, 3>;

std::string text(const Three& v) {
    std::ostringstream out;
    out.precision(9);
    out << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
    return out.str();
}

float broughams(const Three& l, const Three& w, const Three& v) {
    return brougham::raster::interpolate_perspective(l, w, v);
}

// `ulps` units in the last place of the largest |value|.
float within(const Three& values, float ulps) {
    const float largest =
        std::max({std::fabs(values[0]), std::fabs(values[1]), std::fabs(values[2])});
    return ulps * exercise::ulp_of(largest);
}

void expect_value(const Three& l, const Three& w, const Three& v, float expected, float ulps) {
    const float mine = student::perspective_correct(l, w, v);
    EXPECT_NEAR(mine, expected, within(v, ulps))
        << "weights " << text(l) << ", w " << text(w) << ", values " << text(v);
}

// Random screen weights: uniform over the triangle.
Three random_weights(exercise::Random& random) {
    float a = random.uniform(0, 1), b = random.uniform(0, 1);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    return {a, b, 1 - a - b};
}

TEST(Exercise3, MatchesBroughamOnRandomTriangles) {
    exercise::Random random(31);
    for (int i = 0; i < exercise::random_cases; ++i) {
        const Three l = random_weights(random);
        const Three w{random.uniform(0.05f, 200), random.uniform(0.05f, 200),
                      random.uniform(0.05f, 200)};
        const Three v{random.uniform(-100, 100), random.uniform(-100, 100),
                      random.uniform(-100, 100)};
        const float mine = student::perspective_correct(l, w, v);
        ASSERT_NEAR(mine, broughams(l, w, v), within(v, 16))
            << "weights " << text(l) << ", w " << text(w) << ", values " << text(v);
    }
}

TEST(Exercise3, AtAVertexItIsThatVertexsValue) {
    const Three w{0.5f, 3, 40}, v{-2.5f, 7.25f, 1e3f};
    expect_value({1, 0, 0}, w, v, v[0], 4);
    expect_value({0, 1, 0}, w, v, v[1], 4);
    expect_value({0, 0, 1}, w, v, v[2], 4);
}

// On the edge opposite vertex 2 (λ2 = 0) the value there plays no part.
TEST(Exercise3, OnAnEdgeTheOppositeVertexPlaysNoPart) {
    const Three l{0.3f, 0.7f, 0}, w{2, 5, 9};
    EXPECT_EQ(student::perspective_correct(l, w, {1, 4, 0}),
              student::perspective_correct(l, w, {1, 4, -123456}));
}

// When every vertex is at the same depth, perspective changes nothing: the screen-space blend.
TEST(Exercise3, EqualWIsTheScreenSpaceBlend) {
    const Three l{0.2f, 0.3f, 0.5f}, v{10, -4, 2};
    for (const float w : {0.25f, 1.0f, 4.0f, 100.0f})
        expect_value(l, {w, w, w}, v, 0.2f * 10 + 0.3f * -4 + 0.5f * 2, 8);
}

TEST(Exercise3, AConstantStaysThatConstant) {
    exercise::Random random(32);
    for (int i = 0; i < 1000; ++i) {
        const Three l = random_weights(random);
        const Three w{random.uniform(0.05f, 200), random.uniform(0.05f, 200),
                      random.uniform(0.05f, 200)};
        expect_value(l, w, {3.25f, 3.25f, 3.25f}, 3.25f, 4);
    }
}

// The trap. Halfway across the screen between a near vertex (w = 1, value 0) and a far one
// (w = 3, value 1) the surface is a quarter of the way along, not half: (½·0/1 + ½·1/3) /
// (½/1 + ½/3) = 1/4. The screen-space blend says 1/2; interpolating w itself says 3/4.
TEST(Exercise3, HalfwayOnScreenIsNotHalfwayOnTheSurface) {
    expect_value({0.5f, 0.5f, 0}, {1, 3, 1}, {0, 1, 0}, 0.25f, 4);
    expect_value({0.5f, 0.5f, 0}, {3, 1, 1}, {0, 1, 0}, 0.75f, 4);
}

// A floor seen at a grazing angle: a pixel halfway between a vertex 1 unit away and one 100
// units away sees the surface 1/101 of the way from the near one.
TEST(Exercise3, AGrazingFloorIsMostlyNearItsNearVertex) {
    expect_value({0.5f, 0.5f, 0}, {1, 100, 1}, {0, 1, 0}, 1.0f / 101, 4);
}

// Only the ratios of the w matter: a camera twice as far away sees the same surface points.
TEST(Exercise3, OnlyTheRatiosOfTheWMatter) {
    exercise::Random random(33);
    for (int i = 0; i < 1000; ++i) {
        const Three l = random_weights(random);
        const Three w{random.uniform(0.05f, 20), random.uniform(0.05f, 20),
                      random.uniform(0.05f, 20)};
        const Three v{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
        const float scaled = student::perspective_correct(l, {8 * w[0], 8 * w[1], 8 * w[2]}, v);
        ASSERT_NEAR(scaled, student::perspective_correct(l, w, v), within(v, 16))
            << "weights " << text(l) << ", w " << text(w) << " and 8 times that";
    }
}

// Interpolation is linear in the values: the varyings of a sum are the sum of the varyings.
TEST(Exercise3, ItIsLinearInTheValues) {
    exercise::Random random(34);
    for (int i = 0; i < 1000; ++i) {
        const Three l = random_weights(random);
        const Three w{random.uniform(0.05f, 20), random.uniform(0.05f, 20),
                      random.uniform(0.05f, 20)};
        const Three a{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
        const Three b{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
        const Three sum{a[0] + b[0], a[1] + b[1], a[2] + b[2]};
        ASSERT_NEAR(student::perspective_correct(l, w, sum),
                    student::perspective_correct(l, w, a) + student::perspective_correct(l, w, b),
                    1e-5f)
            << "weights " << text(l) << ", w " << text(w);
    }
}

} // namespace
