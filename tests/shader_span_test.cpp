// The span (lane-parallel) form of a shader against its one-fragment form: lane i of fragment_span
// must give exactly the bits of fragment(span.fragment(i)) (raster/shader.hpp, SpanShader),
// including the corner cases random scenes rarely reach — a zero normal, a back face, a fragment
// exactly at a point light, a normal facing away from every light.

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <random>
#include <type_traits>

#include <gtest/gtest.h>

#include "brougham/shading/lambert_shader.hpp"

namespace brougham {
namespace {

std::uint32_t bits_of(float f) {
    return std::bit_cast<std::uint32_t>(f);
}

template <int W>
using Span = raster::FragmentSpan<SurfaceVaryings, W>;

template <int W>
constexpr std::uint32_t all_lanes = (1u << W) - 1;

// Every lane of `span` through both forms; fails naming the lane and channel that differ.
template <int W>
void expect_lanes_match(const LambertShader& shader, const Span<W>& span) {
    raster::SpanColors<W> out;
    shader.fragment_span(span, out);
    for (int i = 0; i < W; ++i) {
        if (!(span.lanes & (1u << i))) continue;
        const std::optional<glm::vec4> one = shader.fragment(span.fragment(i));
        ASSERT_EQ(bool(one), bool(out.kept & (1u << i))) << "lane " << i << " kept";
        if (!one) continue;
        const float lanes[4] = {out.r[i], out.g[i], out.b[i], out.a[i]};
        for (int c = 0; c < 4; ++c)
            ASSERT_EQ(bits_of((*one)[c]), bits_of(lanes[c]))
                << "lane " << i << " channel " << c << ": " << (*one)[c] << " vs " << lanes[c];
    }
}

LambertShader lit_shader(std::mt19937& rng, bool with_ka) {
    std::uniform_real_distribution<float> u(-2.0f, 2.0f), pos(0.0f, 2.0f);
    LambertShader shader;
    shader.albedo = {pos(rng), pos(rng), pos(rng)};
    shader.lights.ambient = {0.05f, 0.1f, 0.15f};
    shader.lights.directional.push_back(
        {glm::normalize(glm::vec3(u(rng), u(rng), u(rng))), {pos(rng), pos(rng), pos(rng)}});
    shader.lights.directional.push_back(
        {glm::normalize(glm::vec3(u(rng), u(rng), u(rng))), {pos(rng), pos(rng), pos(rng)}});
    shader.lights.point.push_back({{u(rng), u(rng), u(rng)}, {pos(rng), pos(rng), pos(rng)}});
    shader.lights.point.push_back({{0.5f, 0.25f, -1.0f}, {3.0f, 2.0f, 1.0f}});
    if (with_ka) shader.maps.ambient_reflectance = glm::vec3(0.3f, 0.2f, 0.1f);
    return shader;
}

template <int W>
Span<W> random_span(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-2.0f, 2.0f), colour(0.0f, 1.0f);
    Span<W> span;
    for (int i = 0; i < W; ++i) {
        for (int k = 0; k < Span<W>::components; ++k) span.varyings[k].set(i, u(rng));
        for (int k = 8; k < 11; ++k) span.varyings[k].set(i, colour(rng));
        span.inv_w.set(i, 1.0f);
        span.x.set(i, float(i) + 0.5f);
    }
    span.y = 0.5f;
    span.front_facing = rng() % 2;
    span.lanes = std::uint32_t(rng()) & all_lanes<W>;
    return span;
}

// Both span widths (raster/shader.hpp): 4 lanes, and 8.
template <class Width>
class ShaderSpan : public testing::Test {};
using SpanWidths = testing::Types<std::integral_constant<int, 4>, std::integral_constant<int, 8>>;
TYPED_TEST_SUITE(ShaderSpan, SpanWidths);

TYPED_TEST(ShaderSpan, LambertLanesEqualTheOneFragmentShaderOnRandomFragments) {
    constexpr int W = TypeParam::value;
    std::mt19937 rng(7);
    for (int trial = 0; trial < 2000; ++trial) {
        const LambertShader shader = lit_shader(rng, trial % 2 == 0);
        expect_lanes_match(shader, random_span<W>(rng));
        if (this->HasFatalFailure()) FAIL() << "trial " << trial;
    }
}

TYPED_TEST(ShaderSpan, LambertLanesEqualTheOneFragmentShaderAtCornerCases) {
    constexpr int W = TypeParam::value;
    std::mt19937 rng(11);
    LambertShader shader = lit_shader(rng, false);
    Span<W> span = random_span<W>(rng);
    span.lanes = all_lanes<W>;
    // Lane 0: a zero normal. Lane 1: exactly at the second point light. Lane 2: a normal facing
    // away from every light. Lane 3: a tiny normal (its squared length underflows to zero).
    for (int k = 3; k < 6; ++k) span.varyings[k].set(0, 0.0f);
    span.varyings[0].set(1, 0.5f), span.varyings[1].set(1, 0.25f), span.varyings[2].set(1, -1.0f);
    span.varyings[3].set(3, 1e-30f), span.varyings[4].set(3, 0.0f), span.varyings[5].set(3, 0.0f);
    for (const bool front : {true, false}) {
        span.front_facing = front;
        expect_lanes_match(shader, span);
        for (DirectionalLightUniform& l : shader.lights.directional) l.to_light = -l.to_light;
        expect_lanes_match(shader, span);
    }
}

TYPED_TEST(ShaderSpan, LambertWithMapsTakesTheOneFragmentPath) {
    constexpr int W = TypeParam::value;
    // A cut-out material (d < 0.5) discards every lane in both forms.
    std::mt19937 rng(3);
    LambertShader shader = lit_shader(rng, false);
    shader.maps.dissolve = 0.25f;
    Span<W> span = random_span<W>(rng);
    span.lanes = all_lanes<W>;
    raster::SpanColors<W> out;
    shader.fragment_span(span, out);
    EXPECT_EQ(out.kept, 0u);
    expect_lanes_match(shader, span);
}

} // namespace
} // namespace brougham
