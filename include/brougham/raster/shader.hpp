#pragma once
// What a shader is: a small struct with uniforms as members, a typed `Varyings` struct, and
// two functions the rasterizer calls.
//
//   struct MyShader {
//       struct Varyings { glm::vec3 normal; glm::vec2 uv; }; // floats only
//       glm::mat4 clip_from_object;                            // uniforms: plain members
//       ShadedVertex<Varyings> vertex(const VertexAttributes& in) const;
//       glm::vec4 fragment(const Fragment<Varyings>& f) const; // or std::optional<glm::vec4>:
//   };                                                         // std::nullopt discards
//
// The shader is a template parameter of the raster loop: no virtual call or std::function per
// fragment, and a course exercise adds a shader without touching the rasterizer.

#include <bit>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <optional>
#include <type_traits>
#include <utility>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "brougham/raster/float_lanes.hpp"
#include "brougham/raster/plane.hpp"

namespace brougham::raster {

// One mesh vertex as the vertex shader sees it (object space). Missing attributes are zero,
// except colour, which is white.
struct VertexAttributes {
    glm::vec3 position{0, 0, 0};
    glm::vec3 normal{0, 0, 0};
    glm::vec2 uv{0, 0};
    glm::vec3 color{1, 1, 1};
};

template <class V>
struct ShadedVertex {
    glm::vec4 clip_position{0, 0, 0, 1};
    V varyings{};
};

// How many floats a varyings struct holds (an empty struct holds none).
template <class V>
inline constexpr int varying_count = std::is_empty_v<V> ? 0 : int(sizeof(V) / sizeof(float));

namespace detail {
struct FragmentFactory;
}

// A fragment: the varyings interpolated perspective-correctly at the shading point (the pixel
// centre), with analytic screen-space derivatives on demand.
template <class V>
struct Fragment {
    V varyings{};
    glm::vec2 position{0, 0}; // window position of the shading point, y down
    bool front_facing = true;

    // (∂/∂x, ∂/∂y) per pixel of varying component `component` (its float index in V), from
    // the planes: for u = P/Q with P = u/w and Q = 1/w, ∂u/∂x = (∂P/∂x − u ∂Q/∂x) / Q.
    glm::vec2 gradient(int component) const {
        const float u = component_value(component);
        const Plane& p = varying_planes_[component];
        return {(p.a - u * inv_w_plane_->a) / inv_w_, (p.b - u * inv_w_plane_->b) / inv_w_};
    }

private:
    // What gradient() reads, set only by the rasterizer (detail::FragmentFactory).
    friend struct detail::FragmentFactory;
    const Plane* varying_planes_ = nullptr;
    const Plane* inv_w_plane_ = nullptr;
    float inv_w_ = 1;

    float component_value(int component) const {
        float v;
        std::memcpy(&v, reinterpret_cast<const char*>(&varyings) + sizeof(float) * component,
                    sizeof v);
        return v;
    }
};

namespace detail {

// The rasterizer's side of Fragment (interpolate_fragment in pixel_stage.hpp,
// FragmentSpan::fragment): a fragment at `position` whose gradient() reads the triangle's
// varying/w planes, its 1/w plane and 1/w at that point. The caller fills in the varyings.
struct FragmentFactory {
    template <class V>
    static Fragment<V> make(glm::vec2 position, bool front_facing, const Plane* varying_planes,
                            const Plane* inv_w_plane, float inv_w) {
        Fragment<V> f;
        f.position = position;
        f.front_facing = front_facing;
        f.varying_planes_ = varying_planes;
        f.inv_w_plane_ = inv_w_plane;
        f.inv_w_ = inv_w;
        return f;
    }
};

} // namespace detail

// W adjacent fragments of one triangle on one pixel row (1×), for shaders that also come in a
// span form (see SpanShader). Component k of lane i is varyings[k][i]; only the lanes whose
// bit is set in `lanes` are shaded. W is one SIMD register of the instruction set the tiled
// rasterizer's span code runs at (raster/detail/tier_loops.hpp): 4 lanes (SSE) on the
// x86-64 baseline, 8 (AVX) with AVX2 or AVX-512. Wider spans would waste more lanes on the
// small triangles of real meshes: 8 is a coverage block's row.
template <class V, int W>
struct FragmentSpan {
    static constexpr int width = W;
    static constexpr int components = varying_count<V>;

    FloatLanes<W> varyings[components > 0 ? components : 1];
    FloatLanes<W> inv_w;
    FloatLanes<W> x; // shading points (x[i], y)
    float y = 0;
    bool front_facing = true;
    std::uint32_t lanes = 0;
    const Plane* varying_planes = nullptr;
    const Plane* inv_w_plane = nullptr;

    // Lane i as the one-fragment shader sees it: the same values, so the same bits.
    Fragment<V> fragment(int i) const {
        Fragment<V> f = detail::FragmentFactory::make<V>({x[i], y}, front_facing, varying_planes,
                                                         inv_w_plane, inv_w[i]);
        if constexpr (components > 0) {
            float lane[components];
            for (int k = 0; k < components; ++k) lane[k] = varyings[k][i];
            std::memcpy(&f.varyings, lane, sizeof lane);
        }
        return f;
    }
};

// What a span shader writes: per lane an RGBA colour, and which lanes it kept (a lane it
// discards, or one not in FragmentSpan::lanes, has its bit clear).
template <int W>
struct SpanColors {
    FloatLanes<W> r, g, b, a;
    std::uint32_t kept = 0;
};

// A set of varying components: bit k is float k of a Varyings struct (at most 32 floats).
using VaryingMask = std::uint32_t;
inline constexpr VaryingMask all_varyings = ~VaryingMask(0);

template <class S>
concept Shader = requires(const S& s, const VertexAttributes& a,
                          const Fragment<typename S::Varyings>& f) {
    typename S::Varyings;
    requires std::is_trivially_copyable_v<typename S::Varyings>;
    requires std::is_empty_v<typename S::Varyings> || sizeof(typename S::Varyings) %
            sizeof(float) ==
        0;
    requires varying_count<typename S::Varyings>
    <= 32;
    { s.vertex(a) } -> std::same_as<ShadedVertex<typename S::Varyings>>;
    requires std::same_as<decltype(s.fragment(f)), glm::vec4> ||
        std::same_as<decltype(s.fragment(f)), std::optional<glm::vec4>>;
};

// The varying components the shader's fragment reads with its current uniforms. Set-up fits
// planes only for these; every other component gets the zero plane, so it reaches the shader as
// 0 (for 1/w > 0), and neither it nor its gradient may be read. A shader says so with
// `VaryingMask varyings_read() const` (the built-in Lambert reads no uv without a texture and
// no world position without point lights or shadows); one that does not say reads them all.
// Skipping a plane changes no bit of a component that is read.
template <Shader S>
VaryingMask varyings_read_by(const S& shader) {
    if constexpr (requires {
                      { shader.varyings_read() } -> std::same_as<VaryingMask>;
                  })
        return shader.varyings_read();
    else
        return all_varyings;
}

// Whether the shader may discard a fragment. A `fragment` returning glm::vec4 never does; one
// returning std::optional may, unless the shader says when with `bool discards() const` (the
// built-in shaders discard only under an alpha test). It must be true whenever `fragment` can
// return std::nullopt with the current uniforms: for a draw whose shader never discards, the
// tiled rasterizer shades each pixel once, after every depth test of the tile
// (raster/detail/tile_raster.hpp), which gives the same bits only because the last fragment
// to pass the depth test is then the one that is kept.
template <Shader S>
bool may_discard(const S& shader) {
    if constexpr (std::same_as<decltype(shader.fragment(
                                   std::declval<const Fragment<typename S::Varyings>&>())),
                               glm::vec4>)
        return false;
    else if constexpr (requires {
                           { shader.discards() } -> std::same_as<bool>;
                       })
        return shader.discards();
    else
        return true;
}

// The span's lanes one at a time through `fragment` (a discarded lane's bit stays clear): the
// pixel stage's path for a shader without a span form, and a span form's fallback for the
// cases it does not cover.
template <Shader S, int W>
void shade_lanes_one_by_one(const S& shader, const FragmentSpan<typename S::Varyings, W>& span,
                            SpanColors<W>& out) {
    out.kept = 0;
    for (std::uint32_t lanes = span.lanes; lanes != 0; lanes &= lanes - 1) {
        const int i = std::countr_zero(lanes);
        const std::optional<glm::vec4> color = shader.fragment(span.fragment(i));
        if (!color) continue;
        out.r.set(i, color->r), out.g.set(i, color->g), out.b.set(i, color->b);
        out.a.set(i, color->a);
        out.kept |= 1u << i;
    }
}

// A shader that also shades a span of fragments at once, at both span widths (4 and 8):
//
//   template <int W>
//   void fragment_span(const raster::FragmentSpan<Varyings, W>&, raster::SpanColors<W>&) const;
//
// The contract: lane i of fragment_span(span, out) gives exactly the bits
// fragment(span.fragment(i)) gives — the reference rasterizer calls `fragment`, the tiled one
// `fragment_span`, and the bit-identity tests hold them to it. Written with FloatLanes
// (raster/float_lanes.hpp), the one-fragment code's expressions in its order, one lane per
// fragment.
template <class S>
concept SpanShader = Shader<S> &&
    requires(const S& s, const FragmentSpan<typename S::Varyings, 4>& span4, SpanColors<4>& out4,
             const FragmentSpan<typename S::Varyings, 8>& span8, SpanColors<8>& out8) {
    { s.fragment_span(span4, out4) } -> std::same_as<void>;
    { s.fragment_span(span8, out8) } -> std::same_as<void>;
};

} // namespace brougham::raster
