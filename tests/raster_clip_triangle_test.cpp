// clip_triangle on hand-made clip-space input (raster/clipping.hpp): the crack-free rules —
// vertices inside stay bit-exact, an edge clipped as AB or as BA gives the same bits — and
// exact expected polygons where the intersections are exact in float.

#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/raster/clipping.hpp"
#include "support/raster_test_support.hpp"

using namespace brougham;
using namespace brougham::raster;
using brougham::raster_test::SeededRandom;

namespace {

using V = ClipVertex<2>;
const GuardBand band = GuardBand::for_viewport(64, 64);

V vertex(float x, float y, float z, float w, float a = 0, float b = 0) {
    return {{x, y, z, w}, {a, b}};
}

bool same_bits(const V& p, const V& q) {
    return std::memcmp(&p, &q, sizeof(V)) == 0;
}

std::vector<V> vertices_of(const ClippedPolygon<2>& polygon) {
    return {polygon.vertices.begin(), polygon.vertices.begin() + polygon.count};
}

// Equal to `expected` bit for bit, up to which vertex comes first (the winding is kept).
::testing::AssertionResult same_polygon(const std::vector<V>& got, const std::vector<V>& expected) {
    if (got.size() == expected.size())
        for (std::size_t start = 0; start < got.size(); ++start) {
            bool all = true;
            for (std::size_t i = 0; i < got.size() && all; ++i)
                all = same_bits(got[(start + i) % got.size()], expected[i]);
            if (all) return ::testing::AssertionSuccess();
        }
    ::testing::AssertionResult r = ::testing::AssertionFailure();
    r << "got " << got.size() << " vertices:";
    for (const V& v : got)
        r << " (" << v.position.x << ", " << v.position.y << ", " << v.position.z << ", "
          << v.position.w << " | " << v.varyings[0] << ", " << v.varyings[1] << ")";
    r << "; expected " << expected.size() << ":";
    for (const V& v : expected)
        r << " (" << v.position.x << ", " << v.position.y << ", " << v.position.z << ", "
          << v.position.w << " | " << v.varyings[0] << ", " << v.varyings[1] << ")";
    return r;
}

} // namespace

TEST(RasterClipTriangle, TriangleInsideEveryPlaneIsPassedThroughUntouched) {
    const V a = vertex(0.1f, -0.3f, 0.7f, 1.3f, 1, 2), b = vertex(-0.9f, 0.2f, -0.4f, 2.1f, 3, 4),
            c = vertex(0.5f, 0.5f, 0.1f, 0.9f, 5, 6);
    const ClippedPolygon<2> p = clip_triangle(a, b, c, band);
    EXPECT_FALSE(p.clipped);
    EXPECT_TRUE(same_polygon(vertices_of(p), {a, b, c}));
}

TEST(RasterClipTriangle, TriangleOutsideOnePlaneIsRejected) {
    const ClippedPolygon<2> p =
        clip_triangle(vertex(0, 0, -3, 1), vertex(1, 0, -2, 1), vertex(0, 1, -5, 1), band);
    EXPECT_EQ(p.count, 0);
}

// One vertex inside near (z + w = 1), two outside (z + w = −1): both crossings are at t = 1/2,
// exact in float, and the inside vertex keeps its bits.
TEST(RasterClipTriangle, TriangleCrossingNearWithOneVertexInsideBecomesATriangle) {
    const V inside = vertex(0, 0, 0, 1, 0, 8);
    const ClippedPolygon<2> p =
        clip_triangle(inside, vertex(2, 0, -2, 1, 2, 8), vertex(0, 2, -2, 1, 4, 8), band);
    EXPECT_TRUE(p.clipped);
    EXPECT_TRUE(same_polygon(vertices_of(p),
                             {inside, vertex(1, 0, -1, 1, 1, 8), vertex(0, 1, -1, 1, 2, 8)}));
}

// One vertex outside near, two inside: the triangle becomes a quadrilateral, the inside
// vertices bit-exact, the new ones on z = −w at the exact midpoints.
TEST(RasterClipTriangle, TriangleCrossingNearWithTwoVerticesInsideBecomesAQuad) {
    const V outside = vertex(0, 0, -2, 1, 0, 0);
    const V b = vertex(2, 0, 0, 1, 2, 0), c = vertex(0, 2, 0, 1, 0, 2);
    const ClippedPolygon<2> p = clip_triangle(outside, b, c, band);
    EXPECT_TRUE(p.clipped);
    EXPECT_TRUE(
        same_polygon(vertices_of(p), {vertex(1, 0, -1, 1, 1, 0), b, c, vertex(0, 1, -1, 1, 0, 1)}));
}

// Far (z ≤ w) likewise: the crossing lands exactly on z = w.
TEST(RasterClipTriangle, TriangleCrossingFarIsCutExactlyAtFar) {
    const V a = vertex(0, 0, 0, 1, 0, 0), b = vertex(1, 0, 0, 1, 0, 0);
    const ClippedPolygon<2> p = clip_triangle(a, b, vertex(0, 0, 3, 1, 4, 0), band);
    ASSERT_EQ(p.count, 4);
    for (const V& v : vertices_of(p)) EXPECT_LE(v.position.z, v.position.w);
    int on_far = 0;
    for (const V& v : vertices_of(p)) on_far += v.position.z == v.position.w;
    EXPECT_EQ(on_far, 2);
}

// Random triangles crossing near (and sometimes far): every input vertex that is inside every
// plane appears in the output with its exact bits.
TEST(RasterClipTriangle, VerticesInsideKeepTheirBits) {
    SeededRandom rng(11);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
        std::array<V, 3> t;
        for (V& v : t) {
            const float w = float(rng.uniform(0.1, 5));
            v = vertex(float(rng.uniform(-1, 1)) * w, float(rng.uniform(-1, 1)) * w,
                       float(rng.uniform(-2.5, 2.5)) * w, w, float(rng.uniform()),
                       float(rng.uniform()));
        }
        const ClippedPolygon<2> p = clip_triangle(t[0], t[1], t[2], band);
        for (const V& v : t) {
            if (outcode(v.position, band) != 0) continue;
            bool found = false;
            for (const V& out : vertices_of(p)) found = found || same_bits(out, v);
            EXPECT_TRUE(found) << "triangle " << i << " lost an inside vertex's bits";
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

// Two triangles sharing an edge that crosses near, one seeing it as AB and the other as BA:
// the new vertex on that edge has the same bits in both, so no crack opens along it.
TEST(RasterClipTriangle, EdgeClippedAsABOrBAGivesTheSameBits) {
    SeededRandom rng(12);
    for (int i = 0; i < 2000; ++i) {
        const auto random_vertex = [&](bool inside_near) {
            const float w = float(rng.uniform(0.1, 5));
            const float z = float(inside_near ? rng.uniform(-0.9, 0.9) : rng.uniform(-3, -1.1)) * w;
            return vertex(float(rng.uniform(-1, 1)) * w, float(rng.uniform(-1, 1)) * w, z, w,
                          float(rng.uniform()), float(rng.uniform()));
        };
        const V a = random_vertex(true), b = random_vertex(false);
        const V c = random_vertex(true), d = random_vertex(true);
        const std::vector<V> first = vertices_of(clip_triangle(a, b, c, band));
        const std::vector<V> second = vertices_of(clip_triangle(b, a, d, band));
        // The point of AB on the near plane: the output vertices on z = −w that are neither
        // input vertex; AB's is the one both outputs share.
        int shared = 0;
        for (const V& p : first)
            for (const V& q : second)
                if (!same_bits(p, a) && same_bits(p, q)) ++shared;
        EXPECT_EQ(shared, 1) << "triangle pair " << i;
    }
}

// Beyond the guard band, x/y clipping happens and the result stays within it.
TEST(RasterClipTriangle, GuardBandClipsAbsurdlyLargeTriangles) {
    const ClippedPolygon<2> p =
        clip_triangle(vertex(0, 0, 0, 1), vertex(1, 0, 0, 1), vertex(1e8f, 1e8f, 0, 1), band);
    EXPECT_TRUE(p.clipped);
    ASSERT_GE(p.count, 3);
    for (const V& v : vertices_of(p)) {
        EXPECT_LE(v.position.x, band.x * v.position.w * (1 + 1e-6f));
        EXPECT_LE(v.position.y, band.y * v.position.w * (1 + 1e-6f));
    }
}
