// The span (lane-parallel) form of a shader against its one-fragment form: lane i of fragment_span
// must give exactly the bits of fragment(span.fragment(i)) (raster/shader.hpp, SpanShader),
// including the corner cases random scenes rarely reach — a zero normal, a back face, a fragment
// exactly at a point light, a normal facing away from every light.

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "brougham/shading/lambert_shader.hpp"

namespace brougham {
namespace {

using Span = raster::FragmentSpan<SurfaceVaryings>;
constexpr std::uint32_t all_lanes = (1u << Span::width) - 1;

std::uint32_t bits_of(float f) {
    return std::bit_cast<std::uint32_t>(f);
}

// Every lane of `span` through both forms; fails naming the lane and channel that differ.
void expect_lanes_match(const LambertShader& shader, const Span& span) {
    raster::SpanColors out;
    shader.fragment_span(span, out);
    for (int i = 0; i < Span::width; ++i) {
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

Span random_span(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-2.0f, 2.0f), colour(0.0f, 1.0f);
    Span span;
    for (int i = 0; i < Span::width; ++i) {
        for (int k = 0; k < Span::components; ++k) span.varyings[k][i] = u(rng);
        for (int k = 8; k < 11; ++k) span.varyings[k][i] = colour(rng);
        span.inv_w[i] = 1.0f;
        span.x[i] = float(i) + 0.5f;
    }
    span.y = 0.5f;
    span.front_facing = rng() % 2;
    span.lanes = std::uint32_t(rng()) & all_lanes;
    return span;
}

TEST(ShaderSpan, LambertLanesEqualTheOneFragmentShaderOnRandomFragments) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 2000; ++trial) {
        const LambertShader shader = lit_shader(rng, trial % 2 == 0);
        expect_lanes_match(shader, random_span(rng));
        if (HasFatalFailure()) FAIL() << "trial " << trial;
    }
}

TEST(ShaderSpan, LambertLanesEqualTheOneFragmentShaderAtCornerCases) {
    std::mt19937 rng(11);
    LambertShader shader = lit_shader(rng, false);
    Span span = random_span(rng);
    span.lanes = all_lanes;
    // Lane 0: a zero normal. Lane 1: exactly at the second point light. Lane 2: a normal facing
    // away from every light. Lane 3: a tiny normal (its squared length underflows to zero).
    for (int k = 3; k < 6; ++k) span.varyings[k][0] = 0.0f;
    span.varyings[0][1] = 0.5f, span.varyings[1][1] = 0.25f, span.varyings[2][1] = -1.0f;
    span.varyings[3][3] = 1e-30f, span.varyings[4][3] = 0.0f, span.varyings[5][3] = 0.0f;
    for (const bool front : {true, false}) {
        span.front_facing = front;
        expect_lanes_match(shader, span);
        for (DirectionalLightUniform& l : shader.lights.directional) l.to_light = -l.to_light;
        expect_lanes_match(shader, span);
    }
}

TEST(ShaderSpan, LambertWithMapsTakesTheOneFragmentPath) {
    // A cut-out material (d < 0.5) discards every lane in both forms.
    std::mt19937 rng(3);
    LambertShader shader = lit_shader(rng, false);
    shader.maps.dissolve = 0.25f;
    Span span = random_span(rng);
    span.lanes = all_lanes;
    raster::SpanColors out;
    shader.fragment_span(span, out);
    EXPECT_EQ(out.kept, 0u);
    expect_lanes_match(shader, span);
}

} // namespace
} // namespace brougham
