// Exercise 2's checks (ctest -L exercise-2): student::edge_function must equal brougham's
// EdgeFunction exactly (integers: no tolerance), over the whole coordinate range; and
// student::is_top_left must split every tie so that triangles sharing an edge or a vertex
// cover each sample once — never twice, never not at all.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/raster/edge_function.hpp"
#include "check_support.hpp"
#include "edge_function.hpp"

namespace {

using student::FixedPoint2;

std::string text(FixedPoint2 p) {
    return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
}

std::int64_t broughams_edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    return brougham::raster::EdgeFunction::from(a, b).at(p.x, p.y);
}
bool broughams_is_top_left(FixedPoint2 a, FixedPoint2 b) {
    return brougham::raster::EdgeFunction::from(a, b).bias == 0;
}

// Twice the signed area of (a, b, c) in window space: > 0 when they run clockwise on screen.
std::int64_t area2(FixedPoint2 a, FixedPoint2 b, FixedPoint2 c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

using Triangle = std::array<FixedPoint2, 3>;

// The triangle's vertices in clockwise order, as the rasterizer hands them over.
Triangle clockwise(FixedPoint2 a, FixedPoint2 b, FixedPoint2 c) {
    return area2(a, b, c) > 0 ? Triangle{a, b, c} : Triangle{a, c, b};
}

// The rasterizer's rule (edge_function.hpp) with the student's two functions.
bool covers(const Triangle& t, FixedPoint2 p) {
    for (int i = 0; i < 3; ++i) {
        const FixedPoint2 a = t[i], b = t[(i + 1) % 3];
        const std::int64_t e = student::edge_function(a, b, p);
        if (!(e > 0 || (e == 0 && student::is_top_left(a, b)))) return false;
    }
    return true;
}

TEST(Exercise2, EdgeFunctionIsPositiveInsideAClockwiseTriangle) {
    const Triangle t{{{0, 0}, {256, 0}, {0, 256}}}; // right along the top, then down-left, up
    const FixedPoint2 inside{64, 64}, outside{300, 300};
    for (int i = 0; i < 3; ++i)
        EXPECT_GT(student::edge_function(t[i], t[(i + 1) % 3], inside), 0)
            << "edge " << text(t[i]) << " -> " << text(t[(i + 1) % 3]) << " at " << text(inside);
    EXPECT_LT(student::edge_function(t[1], t[2], outside), 0)
        << "(300, 300) is beyond the edge (256, 0) -> (0, 256)";
}

TEST(Exercise2, EdgeFunctionIsZeroOnTheEdgesLine) {
    const FixedPoint2 a{-300, 1000}, b{700, -1500}; // direction (1000, -2500) = 500 · (2, -5)
    for (std::int64_t t = -5; t <= 8; ++t) {
        const FixedPoint2 p{a.x + 2 * 100 * t, a.y - 5 * 100 * t};
        EXPECT_EQ(student::edge_function(a, b, p), 0) << "at " << text(p);
    }
}

TEST(Exercise2, EdgeFunctionMatchesBroughamOnRandomPoints) {
    exercise::Random random(21);
    const std::int64_t r = std::int64_t(1) << 20;
    for (int i = 0; i < exercise::random_cases; ++i) {
        const FixedPoint2 a{random.integer(-r, r), random.integer(-r, r)},
            b{random.integer(-r, r), random.integer(-r, r)},
            p{random.integer(-r, r), random.integer(-r, r)};
        ASSERT_EQ(student::edge_function(a, b, p), broughams_edge_function(a, b, p))
            << "a = " << text(a) << ", b = " << text(b) << ", p = " << text(p);
    }
}

// Vertices anywhere the guard band allows, |coordinate| < 2^29 sub-pixel units: the products
// reach 2^60, beyond int32 and beyond a double's 53 exact bits.
TEST(Exercise2, EdgeFunctionIsExactAtTheLargestCoordinates) {
    const std::int64_t m = (std::int64_t(1) << 29) - 1;
    const FixedPoint2 corners[] = {{-m, -m}, {m, -m}, {m, m}, {-m, m}, {m, 1}, {1, -m}};
    for (const FixedPoint2 a : corners)
        for (const FixedPoint2 b : corners)
            for (const FixedPoint2 p : corners)
                ASSERT_EQ(student::edge_function(a, b, p), broughams_edge_function(a, b, p))
                    << "a = " << text(a) << ", b = " << text(b) << ", p = " << text(p);
    exercise::Random random(22);
    for (int i = 0; i < exercise::random_cases; ++i) {
        const FixedPoint2 a{random.integer(-m, m), random.integer(-m, m)},
            b{random.integer(-m, m), random.integer(-m, m)},
            p{random.integer(-m, m), random.integer(-m, m)};
        ASSERT_EQ(student::edge_function(a, b, p), broughams_edge_function(a, b, p))
            << "a = " << text(a) << ", b = " << text(b) << ", p = " << text(p);
    }
}

// y points down: the top edge of a clockwise triangle runs to the right.
TEST(Exercise2, ATopEdgeIsHorizontalAndRunsRight) {
    EXPECT_TRUE(student::is_top_left({0, 0}, {256, 0}));
    EXPECT_TRUE(student::is_top_left({-1000, 77}, {5, 77}));
}

TEST(Exercise2, AHorizontalEdgeRunningLeftIsABottomEdge) {
    EXPECT_FALSE(student::is_top_left({256, 0}, {0, 0}));
    EXPECT_FALSE(student::is_top_left({5, 77}, {-1000, 77}));
}

// The inside is on the right of a clockwise edge: an edge going up (y decreasing) has the
// inside to its right, so it is the triangle's left edge.
TEST(Exercise2, ALeftEdgeRunsUp) {
    EXPECT_TRUE(student::is_top_left({0, 256}, {0, 0}));
    EXPECT_TRUE(student::is_top_left({10, 256}, {0, 0}));
    EXPECT_TRUE(student::is_top_left({0, 256}, {10, 0}));
}

TEST(Exercise2, ARightEdgeRunsDown) {
    EXPECT_FALSE(student::is_top_left({0, 0}, {0, 256}));
    EXPECT_FALSE(student::is_top_left({0, 0}, {10, 256}));
    EXPECT_FALSE(student::is_top_left({10, 0}, {0, 256}));
}

TEST(Exercise2, IsTopLeftMatchesBroughamInEveryDirection) {
    for (std::int64_t dy = -3; dy <= 3; ++dy)
        for (std::int64_t dx = -3; dx <= 3; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const FixedPoint2 a{100, 100}, b{100 + 97 * dx, 100 + 97 * dy};
            EXPECT_EQ(student::is_top_left(a, b), broughams_is_top_left(a, b))
                << "edge " << text(a) << " -> " << text(b);
        }
    exercise::Random random(23);
    for (int i = 0; i < exercise::random_cases; ++i) {
        const FixedPoint2 a{random.integer(-4096, 4096), random.integer(-4096, 4096)},
            b{random.integer(-4096, 4096), random.integer(-4096, 4096)};
        if (a.x == b.x && a.y == b.y) continue;
        ASSERT_EQ(student::is_top_left(a, b), broughams_is_top_left(a, b))
            << "edge " << text(a) << " -> " << text(b);
    }
}

// Two triangles on either side of one edge, and samples on the edge itself: each sample
// belongs to exactly one of them, whatever the edge's direction.
TEST(Exercise2, ASharedEdgeIsOwnedByExactlyOneTriangle) {
    exercise::Random random(24);
    for (int i = 0; i < 2000; ++i) {
        // a and b = a + k (u, v): the lattice points a + j (u, v) lie on the edge exactly.
        const FixedPoint2 a{random.integer(-2000, 2000), random.integer(-2000, 2000)};
        const std::int64_t u = random.integer(-6, 6), v = random.integer(-6, 6), k = 40;
        if (u == 0 && v == 0) continue;
        const FixedPoint2 b{a.x + k * u, a.y + k * v};
        // One apex on each side of the line: c = midpoint ± a step along the normal (−v, u).
        const std::int64_t s = random.integer(3, 60);
        const FixedPoint2 mid{a.x + k / 2 * u, a.y + k / 2 * v};
        const FixedPoint2 c1{mid.x - s * v, mid.y + s * u}, c2{mid.x + s * v, mid.y - s * u};
        const Triangle t1 = clockwise(a, b, c1), t2 = clockwise(a, b, c2);
        for (std::int64_t j = 1; j < k; ++j) {
            const FixedPoint2 p{a.x + j * u, a.y + j * v};
            const int owners = int(covers(t1, p)) + int(covers(t2, p));
            ASSERT_EQ(owners, 1) << "the sample " << text(p) << " on the shared edge " << text(a)
                                 << " - " << text(b) << " is covered " << owners << " times";
        }
    }
}

// Triangles fanned around a centre that is itself a sample, their edges through samples: in
// the fan's square every sample is covered exactly once, the centre included.
TEST(Exercise2, AFanCoversEverySampleAroundItsCentreOnce) {
    const FixedPoint2 centre{0, 0};
    const std::int64_t r = 64 * 256;
    // 16 rim points on the square of half-side r, so edges have slopes 0, ±1/2, ±1, ±2, ∞.
    const std::vector<FixedPoint2> rim{
        {r, 0},  {r, r / 2},   {r, r},   {r / 2, r},   {0, r},  {-r / 2, r}, {-r, r}, {-r, r / 2},
        {-r, 0}, {-r, -r / 2}, {-r, -r}, {-r / 2, -r}, {0, -r}, {r / 2, -r}, {r, -r}, {r, -r / 2}};
    std::vector<Triangle> fan;
    for (std::size_t i = 0; i < rim.size(); ++i)
        fan.push_back(clockwise(centre, rim[i], rim[(i + 1) % rim.size()]));
    for (std::int64_t y = -r + 256; y < r; y += 128)
        for (std::int64_t x = -r + 256; x < r; x += 128) {
            int n = 0;
            for (const Triangle& t : fan) n += covers(t, {x, y});
            ASSERT_EQ(n, 1) << "the sample " << text({x, y}) << " is covered " << n << " times";
        }
}

// A grid of squares, each split into four triangles at its centre, every vertex on a pixel
// centre: the edges run through pixel centres horizontally, vertically and diagonally. Every
// sample inside is covered once; on the grid's border the top and left edges own theirs.
TEST(Exercise2, AGridOfSquaresLeavesNoGapAndDrawsNothingTwice) {
    const std::int64_t side = 8 * 256, cells = 6;
    std::vector<Triangle> triangles;
    for (std::int64_t j = 0; j < cells; ++j)
        for (std::int64_t i = 0; i < cells; ++i) {
            const std::int64_t x0 = 128 + i * side, y0 = 128 + j * side;
            const FixedPoint2 p00{x0, y0}, p10{x0 + side, y0}, p11{x0 + side, y0 + side},
                p01{x0, y0 + side}, c{x0 + side / 2, y0 + side / 2};
            for (const auto& [u, w] : {std::pair{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}})
                triangles.push_back(clockwise(u, w, c));
        }
    const std::int64_t lo = 128, hi = 128 + cells * side;
    for (std::int64_t y = lo - 256; y <= hi + 256; y += 256)
        for (std::int64_t x = lo - 256; x <= hi + 256; x += 256) {
            int n = 0;
            for (const Triangle& t : triangles) n += covers(t, {x, y});
            // The grid's top and left border samples are in; its bottom and right ones out.
            const int expected = x >= lo && x < hi && y >= lo && y < hi ? 1 : 0;
            ASSERT_EQ(n, expected)
                << "the pixel centre " << text({x, y}) << " is covered " << n << " times";
        }
}

} // namespace
