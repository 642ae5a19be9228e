#pragma once
// What a frame's arena holds of a set-up triangle (raster/triangle_setup.hpp) between the
// primitive stage and the tile pass: only what cannot be derived again. A dense scene's set-up
// triangles are written once and read back by every tile they reach, from memory rather than
// cache once there are more than a few thousand, so their size is the stage's traffic.
//
//   vertices  the snapped positions in int32: they are below 2^29 sub-pixel units
//             (raster/fixed_point.hpp); the edge functions follow from them
//   box       the inclusive pixel box in uint16 (frames are at most max_image_side on a side)
//   facing    front_facing
//   planes    depth, 1/w, then the planes of the varying components the shader reads
//             (varyings_read_by in raster/shader.hpp), in component order; every other
//             component's plane is the zero plane, which needs no bytes
// A triangle of the built-in Lambert without a texture or point lights (6 of its 11 components
// read) packs into 132 bytes, against 344 for the SetupTriangle.
// Every record of a draw has the same size (PackedLayout::bytes). unpack rebuilds the set-up
// triangle field for field — the edges by the very EdgeFunction::from calls of set-up — into a
// SetupTriangle whose unread planes are already zero, writing only the read ones: a tile's loop
// keeps one such triangle and unpacks each binned triangle over it.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "brougham/image/image.hpp"
#include "brougham/raster/edge_function.hpp"
#include "brougham/raster/fixed_point.hpp"
#include "brougham/raster/plane.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/raster/triangle_setup.hpp"

namespace brougham::raster::detail {

static_assert(max_image_side <= 65536, "a packed triangle's box is uint16");

// The fields every packed triangle starts with.
struct PackedHead {
    std::int32_t x[3], y[3]; // sub-pixel vertices, clockwise on screen
    std::uint16_t min_x, min_y, max_x, max_y;
    std::uint32_t front_facing;
    Plane depth, inv_w;
};

// Where a draw's packed triangles keep their varying planes.
struct PackedLayout {
    std::array<std::uint8_t, 32> read{}; // read[j]: the component of the j-th stored plane
    int read_count = 0;
    std::size_t bytes = sizeof(PackedHead); // of one packed triangle

    static PackedLayout of(VaryingMask read, int components) {
        PackedLayout layout;
        for (int k = 0; k < components; ++k)
            if ((read >> k) & 1u) layout.read[std::size_t(layout.read_count++)] = std::uint8_t(k);
        layout.bytes = sizeof(PackedHead) + std::size_t(layout.read_count) * sizeof(Plane);
        return layout;
    }
};

inline PackedHead packed_head(const std::byte* packed) {
    PackedHead head;
    std::memcpy(&head, packed, sizeof head);
    return head;
}

// The share of its pixel box the triangle covers: its area over the box's, at most 1.
inline float box_fill(const PackedHead& head) {
    const std::int64_t area2 =
        (std::int64_t(head.x[1]) - head.x[0]) * (std::int64_t(head.y[2]) - head.y[0]) -
        (std::int64_t(head.x[2]) - head.x[0]) * (std::int64_t(head.y[1]) - head.y[0]);
    const double area = double(area2) / double(2 * subpixel_scale * subpixel_scale);
    const double box = double(head.max_x - head.min_x + 1) * double(head.max_y - head.min_y + 1);
    return float(std::min(1.0, area / box));
}

// Writes tri into the layout.bytes bytes at `out`.
template <int N>
void pack(const SetupTriangle<N>& tri, const PackedLayout& layout, std::byte* out) {
    PackedHead head;
    for (int i = 0; i < 3; ++i) {
        head.x[i] = std::int32_t(tri.vertices[std::size_t(i)].x);
        head.y[i] = std::int32_t(tri.vertices[std::size_t(i)].y);
    }
    head.min_x = std::uint16_t(tri.min_x), head.min_y = std::uint16_t(tri.min_y);
    head.max_x = std::uint16_t(tri.max_x), head.max_y = std::uint16_t(tri.max_y);
    head.front_facing = tri.front_facing;
    head.depth = tri.depth;
    head.inv_w = tri.inv_w;
    std::memcpy(out, &head, sizeof head);
    std::byte* planes = out + sizeof head;
    for (int j = 0; j < layout.read_count; ++j)
        std::memcpy(planes + std::size_t(j) * sizeof(Plane),
                    &tri.varyings[layout.read[std::size_t(j)]], sizeof(Plane));
}

// Everything of the packed triangle but its varying planes, into `out`.
template <int N>
void unpack_geometry(const std::byte* packed, SetupTriangle<N>& out) {
    const PackedHead head = packed_head(packed);
    for (int i = 0; i < 3; ++i) out.vertices[std::size_t(i)] = {head.x[i], head.y[i]};
    for (int i = 0; i < 3; ++i)
        out.edges[std::size_t(i)] = EdgeFunction::from(out.vertices[std::size_t((i + 1) % 3)],
                                                       out.vertices[std::size_t((i + 2) % 3)]);
    out.min_x = head.min_x, out.min_y = head.min_y, out.max_x = head.max_x, out.max_y = head.max_y;
    out.front_facing = head.front_facing != 0;
    out.depth = head.depth;
    out.inv_w = head.inv_w;
}

// The whole triangle, over `out`, whose planes of components the layout does not read must
// be zero (as a value-initialized SetupTriangle's are): the set-up triangle pack was given.
template <int N>
void unpack(const std::byte* packed, const PackedLayout& layout, SetupTriangle<N>& out) {
    unpack_geometry(packed, out);
    const std::byte* planes = packed + sizeof(PackedHead);
    for (int j = 0; j < layout.read_count; ++j)
        std::memcpy(&out.varyings[layout.read[std::size_t(j)]],
                    planes + std::size_t(j) * sizeof(Plane), sizeof(Plane));
}

} // namespace brougham::raster::detail
