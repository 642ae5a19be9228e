// The fill rule (docs/design.md §3): a sample is covered when it is inside all three edges, and a
// sample exactly on an edge belongs to the triangle for which that edge is top or left, in
// y-down window space. Small cases have hand-written expected pixels; random cases are checked
// against the independent oracle in support/raster_test_support.
//
// All vertices are placed at exact window positions (see ndc_from_window): 8 × 8 and 32 × 32
// viewports, whose half-sizes are powers of two.

#include <sstream>

#include <gtest/gtest.h>

#include "support/raster_test_support.hpp"

using namespace brougham;
using namespace brougham::raster_test;

namespace {

constexpr int small = 8; // side of the hand-drawn cases' viewport

// '.' where the oracle covers nothing, else the 1-based index of the covering triangle ('*' if
// several do: never expected of a pair sharing an edge).
std::vector<std::string> oracle_picture(const std::vector<WindowTriangle>& triangles, int size) {
    std::vector<std::string> picture(std::size_t(size), std::string(std::size_t(size), '.'));
    for (std::size_t i = 0; i < triangles.size(); ++i)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                if (oracle_covers(triangles[i], x + 0.5, y + 0.5)) {
                    char& c = picture[std::size_t(y)][std::size_t(x)];
                    c = c == '.' ? char('1' + i) : '*';
                }
    return picture;
}

CountMap count_map_of(const std::vector<std::string>& picture, int size) {
    CountMap map(size, size);
    for (int y = 0; y < int(picture.size()); ++y)
        for (int x = 0; x < int(picture[std::size_t(y)].size()); ++x)
            if (picture[std::size_t(y)][std::size_t(x)] != '.') map.at(x, y) = 1;
    return map;
}

struct HandCase {
    const char* name;
    std::vector<WindowTriangle> triangles; // triangle i is drawn with object id i + 1
    std::vector<std::string> expected;     // rows from the top; unlisted pixels are '.'
};

// Pairs (and one fan) whose expected pixels were worked out by hand; comments give the reason.
std::vector<HandCase> hand_cases() {
    return {
        // The square (0.5, 0.5)–(2.5, 2.5): its left and top edges pass through sample centres
        // and are in, its right and bottom edges too and are out; the diagonal (through the
        // samples (0.5, 0.5) and (1.5, 1.5)) is a left edge of the upper-right triangle only.
        {"square_split_on_a_diagonal_through_samples",
         {{{{0.5, 0.5}, {2.5, 0.5}, {2.5, 2.5}}}, {{{0.5, 0.5}, {2.5, 2.5}, {0.5, 2.5}}}},
         {"11", "21"}},
        // A vertical shared edge x = 2.5 through the samples of column 2: left edge of the
        // right triangle. The apex (2.5, 0.5) lies on a right edge of both: not covered.
        {"shared_vertical_edge_through_samples",
         {{{{2.5, 0.5}, {2.5, 4.5}, {0.5, 4.5}}}, {{{2.5, 0.5}, {4.5, 4.5}, {2.5, 4.5}}}},
         {"........", "..2.....", ".12.....", ".122...."}},
        // A horizontal shared edge y = 2.5 through the samples of row 2: the top edge of the
        // lower triangle, which also owns the left vertex (2.5 is on its top and left edges).
        {"shared_horizontal_edge_through_samples",
         {{{{0.5, 2.5}, {4.5, 2.5}, {2.5, 0.5}}}, {{{0.5, 2.5}, {2.5, 4.5}, {4.5, 2.5}}}},
         {"........", ".11.....", "2222....", ".22....."}},
        // A diagonal from (0.25, 0.25) to (3.75, 2.75) that meets no sample (10i − 14j = 1 has
        // no integer solution): each sample is on one side of it.
        {"shared_diagonal_between_samples",
         {{{{0.25, 0.25}, {3.75, 0.25}, {3.75, 2.75}}},
          {{{0.25, 0.25}, {3.75, 2.75}, {0.25, 2.75}}}},
         {"2111", "2211", "2221"}},
        // A vertex exactly on the sample (1.5, 1.5), where a top and a left edge meet: covered.
        // The opposite triangle's vertex (3.5, 3.5) on a right and a bottom edge: not covered;
        // the shared hypotenuse through (2.5, 2.5) is the second triangle's left edge.
        {"vertices_on_pixel_centres",
         {{{{1.5, 1.5}, {3.5, 1.5}, {1.5, 3.5}}}, {{{3.5, 3.5}, {1.5, 3.5}, {3.5, 1.5}}}},
         {"........", ".11.....", ".12....."}},
        // Four sub-pixel triangles around the sample (2.5, 2.5), one vertex on it: only the
        // lower-right one, whose edges from that vertex run right (top) and down (left), has it.
        {"sub_pixel_fan_around_a_sample",
         {{{{2.5, 2.5}, {2.75, 2.5}, {2.5, 2.75}}},
          {{{2.5, 2.5}, {2.5, 2.75}, {2.25, 2.5}}},
          {{{2.5, 2.5}, {2.25, 2.5}, {2.5, 2.25}}},
          {{{2.5, 2.5}, {2.5, 2.25}, {2.75, 2.5}}}},
         {"........", "........", "..1....."}},
        // Two sub-pixel triangles sharing the horizontal edge y = 2.5 through the sample: the
        // lower one's top edge.
        {"sub_pixel_pair_sharing_an_edge_through_a_sample",
         {{{{2.25, 2.5}, {2.5, 2.25}, {2.75, 2.5}}}, {{{2.25, 2.5}, {2.75, 2.5}, {2.5, 2.75}}}},
         {"........", "........", "..2....."}},
        // A sub-pixel triangle strictly around a sample, and one that contains none.
        {"sub_pixel_triangles",
         {{{{2.25, 2.25}, {2.75, 2.375}, {2.375, 2.75}}},
          {{{5.0625, 5.0625}, {5.375, 5.125}, {5.125, 5.375}}}},
         {"........", "........", "..1....."}},
    };
}

std::vector<WindowTriangle> transformed(const std::vector<WindowTriangle>& triangles, int symmetry,
                                        int rotate_vertices, bool reverse) {
    std::vector<WindowTriangle> out;
    for (const WindowTriangle& t : triangles) {
        WindowTriangle m;
        for (int i = 0; i < 3; ++i)
            m[std::size_t(i)] =
                square_symmetry(symmetry, t[std::size_t((i + rotate_vertices) % 3)], small);
        if (reverse) std::swap(m[1], m[2]);
        out.push_back(m);
    }
    return out;
}

std::string describe(const std::vector<WindowTriangle>& triangles) {
    std::ostringstream s;
    for (const WindowTriangle& t : triangles) {
        s << "{";
        for (const glm::dvec2& p : t) s << "(" << p.x << ", " << p.y << ")";
        s << "} ";
    }
    return s.str();
}

} // namespace

template <class Rasterizer>
class RasterFillRule : public ::testing::Test {};
TYPED_TEST_SUITE(RasterFillRule, RasterizerTypes);

TYPED_TEST(RasterFillRule, HandDrawnCasesCoverExactlyTheExpectedPixels) {
    for (const HandCase& c : hand_cases()) {
        SCOPED_TRACE(c.name);
        Framebuffer fb(small, small, 1);
        draw_window_triangles<TypeParam>(fb, c.triangles);
        EXPECT_TRUE(coverage_matches(c.expected, fb));
    }
}

// The oracle is itself checked against the hand-drawn answers before it judges anything else.
TYPED_TEST(RasterFillRule, OracleAgreesWithTheHandDrawnCases) {
    for (const HandCase& c : hand_cases()) {
        SCOPED_TRACE(c.name);
        std::vector<std::string> want(std::size_t(small), std::string(std::size_t(small), '.'));
        for (std::size_t y = 0; y < c.expected.size(); ++y)
            for (std::size_t x = 0; x < c.expected[y].size(); ++x) want[y][x] = c.expected[y][x];
        EXPECT_EQ(oracle_picture(c.triangles, small), want);
    }
}

// A vertex on a pixel centre shared by a fan of 8 triangles: the union is the square
// (1.5, 1.5)–(5.5, 5.5), so exactly pixels x, y ∈ {1, …, 4} once each, the centre included.
TYPED_TEST(RasterFillRule, FanAroundAPixelCentreCoversItsSquareOnce) {
    const glm::dvec2 centre{3.5, 3.5};
    const std::array<glm::dvec2, 8> rim{{{1.5, 1.5},
                                         {3.5, 1.5},
                                         {5.5, 1.5},
                                         {5.5, 3.5},
                                         {5.5, 5.5},
                                         {3.5, 5.5},
                                         {1.5, 5.5},
                                         {1.5, 3.5}}};
    std::vector<WindowTriangle> fan;
    for (std::size_t i = 0; i < rim.size(); ++i) fan.push_back({centre, rim[i], rim[(i + 1) % 8]});
    Framebuffer fb(small, small, 1);
    draw_window_triangles<TypeParam>(fb, fan);
    EXPECT_TRUE(overdraw_matches(
        count_map_of({"........", ".1111...", ".1111...", ".1111...", ".1111..."}, small), fb));
}

// Every hand case under the 8 symmetries of the square, every starting vertex and both
// windings: the fill rule is not symmetric, so the oracle gives each orientation's answer,
// and every pair still covers each sample at most once.
TYPED_TEST(RasterFillRule, EveryOrientationOfEveryPairMatchesTheOracle) {
    for (const HandCase& c : hand_cases())
        for (int symmetry = 0; symmetry < 8; ++symmetry)
            for (int rotate = 0; rotate < 3; ++rotate)
                for (bool reverse : {false, true}) {
                    const std::vector<WindowTriangle> tris =
                        transformed(c.triangles, symmetry, rotate, reverse);
                    SCOPED_TRACE(std::string(c.name) + " symmetry " + std::to_string(symmetry) +
                                 " rotate " + std::to_string(rotate) +
                                 (reverse ? " reversed " : " ") + describe(tris));
                    const std::vector<std::string> expected = oracle_picture(tris, small);
                    for (const std::string& row : expected)
                        ASSERT_EQ(row.find('*'), std::string::npos) << "oracle double-covers";
                    Framebuffer fb(small, small, 1);
                    draw_window_triangles<TypeParam>(fb, tris);
                    EXPECT_TRUE(coverage_matches(expected, fb));
                }
}

// Slivers sharing their long edge, a line of slope 1/2 through the samples (2.5, 1.5) and
// (4.5, 2.5): a 1/256-px-thin triangle on each side. Each of those samples is covered once.
TYPED_TEST(RasterFillRule, SliverPairSharingAnEdgeThroughSamplesCoversThemOnce) {
    const double thin = 1.0 / 256;
    const std::vector<WindowTriangle> pair{{{{0.5, 0.5}, {6.5, 3.5}, {6.5, 3.5 - thin}}},
                                           {{{0.5, 0.5}, {6.5, 3.5 + thin}, {6.5, 3.5}}}};
    for (int symmetry = 0; symmetry < 8; ++symmetry) {
        SCOPED_TRACE("symmetry " + std::to_string(symmetry));
        const std::vector<WindowTriangle> tris = transformed(pair, symmetry, 0, false);
        Framebuffer fb(small, small, 1);
        draw_window_triangles<TypeParam>(fb, tris);
        for (const glm::dvec2 on_edge : {glm::dvec2{2.5, 1.5}, glm::dvec2{4.5, 2.5}}) {
            const glm::dvec2 p = square_symmetry(symmetry, on_edge, small);
            EXPECT_EQ(fb.overdraw()[fb.pixel_index(int(p.x), int(p.y))], 1u)
                << "sample (" << p.x << ", " << p.y << ")";
        }
        EXPECT_TRUE(coverage_matches(oracle_picture(tris, small), fb));
    }
}

namespace {

// A random window coordinate on a grid of 1/2 (edges through sample centres are frequent),
// 1/16 or 1/256 px, within [−4, 36] so some triangles leave the 32 × 32 viewport.
double random_coordinate(SeededRandom& rng, int grid) {
    return double(rng.integer(-4 * grid, 36 * grid)) / grid;
}

glm::dvec2 random_point(SeededRandom& rng, int grid) {
    return {random_coordinate(rng, grid), random_coordinate(rng, grid)};
}

} // namespace

// Random triangles and slivers, each drawn alone, against the oracle at every pixel.
TYPED_TEST(RasterFillRule, RandomTrianglesMatchTheOracle) {
    constexpr int size = 32;
    constexpr std::uint32_t seed = 20240603;
    SeededRandom rng(seed);
    Framebuffer fb(size, size, 1);
    for (int i = 0; i < 3000; ++i) {
        const int grid = std::array<int, 3>{2, 16, 256}[std::size_t(i % 3)];
        WindowTriangle t{random_point(rng, grid), random_point(rng, grid), random_point(rng, grid)};
        if (i % 4 == 3) // a sliver: the third vertex 1/256 px off the first edge's midpoint
            t[2] = 0.5 * (t[0] + t[1]) + glm::dvec2(rng.coin() ? 1.0 / 256 : -1.0 / 256, 0);
        fb.clear(glm::vec4(0));
        draw_window_triangles<TypeParam>(fb, {t});
        ASSERT_TRUE(overdraw_matches(oracle_overdraw({t}, size, size), fb))
            << "seed " << seed << ", triangle " << i << ": " << describe({t});
    }
}

// Random pairs sharing an edge, their third vertices on opposite sides: never both, never
// neither, exactly as the oracle says.
TYPED_TEST(RasterFillRule, RandomPairsSharingAnEdgeMatchTheOracle) {
    constexpr int size = 32;
    constexpr std::uint32_t seed = 7;
    SeededRandom rng(seed);
    Framebuffer fb(size, size, 1);
    for (int i = 0; i < 1500; ++i) {
        const int grid = std::array<int, 3>{2, 16, 256}[std::size_t(i % 3)];
        const glm::dvec2 a = random_point(rng, grid), b = random_point(rng, grid);
        glm::dvec2 c = random_point(rng, grid), d = random_point(rng, grid);
        const auto side = [&](glm::dvec2 p) {
            return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        };
        if (side(c) == 0 || side(d) == 0) continue;
        if ((side(c) > 0) == (side(d) > 0)) d = a + b - d; // reflect d through the midpoint
        if ((side(c) > 0) == (side(d) > 0)) continue;
        const std::vector<WindowTriangle> pair{
            {a, b, c}, rng.coin() ? WindowTriangle{b, a, d} : WindowTriangle{a, b, d}};
        const CountMap expected = oracle_overdraw(pair, size, size);
        ASSERT_LE(expected.max(), 1) << "oracle double-covers " << describe(pair);
        fb.clear(glm::vec4(0));
        draw_window_triangles<TypeParam>(fb, pair);
        ASSERT_TRUE(overdraw_matches(expected, fb))
            << "seed " << seed << ", pair " << i << ": " << describe(pair);
    }
}
