// The "write your own shader" example (examples/custom_shader/toon_shader.hpp) builds against the
// public headers, draws on both rasterizers bit for bit, and gives the bands it promises. Also: the
// built-in textured Blinn-Phong with point lights is bit-identical on both rasterizers, and a
// mesh drawn as triangle sub-ranges equals the mesh drawn whole.

#include <algorithm>
#include <cstring>
#include <set>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "../examples/custom_shader/toon_shader.hpp"
#include "brougham/assets/mesh_loader.hpp"
#include "brougham/assets/texture.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/math/transform.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/shading/blinn_phong_shader.hpp"
#include "support/shading_test_support.hpp"

namespace brougham {
namespace {

bool same_bits(const Framebuffer& a, const Framebuffer& b) {
    return a.colors().size() == b.colors().size() &&
           std::memcmp(a.colors().data(), b.colors().data(),
                       a.colors().size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.depths().data(), b.depths().data(), a.depths().size() * sizeof(float)) ==
               0 &&
           a.object_ids() == b.object_ids();
}

// A shader reads a Fragment's varyings, position, front_facing and gradient(); the planes and
// 1/w that gradient() reads are set by the rasterizer alone (raster::detail::FragmentFactory).
template <class F>
concept ExposesRasterizerFields = (requires(const F& f) { f.varying_planes_; }) ||
                                  (requires(const F& f) { f.inv_w_plane_; }) ||
                                  (requires(const F& f) { f.inv_w_; });
static_assert(!ExposesRasterizerFields<raster::Fragment<ToonShader::Varyings>>);

const glm::mat4 view = glm::lookAt(glm::vec3(0.6f, 0.8f, 3.0f), glm::vec3(0), glm::vec3(0, 1, 0));
const glm::mat4 projection = glm::perspective(glm::radians(40.0f), 1.5f, 0.1f, 20.0f);

TEST(ShadingExampleShader, ToonShaderDrawsTheSameBitsOnBothRasterizersInFlatBands) {
    const Mesh sphere = shading_test::unit_sphere(96, 48);
    ToonShader shader;
    shader.clip_from_object = projection * view;
    shader.camera_position = {0.6f, 0.8f, 3.0f};
    shader.to_light = glm::normalize(glm::vec3(0.5f, 1.0f, 0.8f));
    shader.bands = 3;
    Framebuffer reference(150, 100, 1), tiled(150, 100, 1);
    reference.clear({0, 0, 1, 1});
    tiled.clear({0, 0, 1, 1});
    raster::DrawStats stats;
    raster::ReferenceRasterizer{}.draw(sphere, shader, {}, reference, stats);
    raster::TiledRasterizer(2).draw(sphere, shader, {}, tiled, stats);
    EXPECT_TRUE(same_bits(reference, tiled));
    // Only the outline colour and the three band colours appear on the sphere.
    std::set<float> reds;
    for (std::size_t p = 0; p < reference.colors().size(); ++p)
        if (reference.object_ids()[p] != 0) reds.insert(reference.colors()[p].r);
    EXPECT_LE(reds.size(), 4u);
    EXPECT_GE(reds.size(), 3u);
}

// Spot with its texture, two coloured point lights and a directional one, Blinn-Phong, MSAA and
// 1×, culling on and off: the reference and the tiled rasterizer agree to the bit; and drawing
// the triangles as three sub-ranges gives the bits of one whole draw.
TEST(ShadingExampleShader, TexturedBlinnPhongIsBitIdenticalOnBothRasterizersAndInSubRanges) {
    Diagnostics diagnostics;
    const Mesh cow = load_obj(BROUGHAM_SOURCE_DIR "/scenes/meshes/spot/cow.obj", diagnostics);
    const Texture texture =
        load_texture(BROUGHAM_SOURCE_DIR "/scenes/meshes/spot/cow_texture.png", ColorSpace::srgb);
    for (const int samples : {1, 4})
        for (const raster::FaceCull cull : {raster::FaceCull::back, raster::FaceCull::none}) {
            const glm::mat4 world_from_object =
                glm::rotate(glm::mat4(1.0f), 2.2f, glm::vec3(0, 1, 0));
            BlinnPhongShader shader;
            shader.clip_from_object = projection * view * world_from_object;
            shader.world_from_object = world_from_object;
            shader.normal_matrix = normal_matrix_of(world_from_object);
            shader.camera_position = {0.6f, 0.8f, 3.0f};
            shader.albedo = {1, 1, 1};
            shader.specular = {0.5f, 0.5f, 0.5f};
            shader.shininess = 40;
            shader.lights.ambient = {0.05f, 0.05f, 0.08f};
            shader.lights.directional.push_back(
                {glm::normalize(glm::vec3(0.2f, 1, 0.3f)), {0.4f, 0.4f, 0.4f}});
            shader.lights.point.push_back({{-1.5f, 1.0f, 1.0f}, {2.0f, 0.8f, 0.3f}});
            shader.lights.point.push_back({{1.5f, 0.5f, 1.5f}, {0.3f, 0.6f, 2.0f}});
            shader.maps.color_texture = &texture;
            raster::DrawSettings settings;
            settings.cull = cull;
            Framebuffer reference(160, 120, samples), tiled(160, 120, samples),
                ranges(160, 120, samples);
            for (Framebuffer* fb : {&reference, &tiled, &ranges}) fb->clear({0.1f, 0.1f, 0.1f, 1});
            raster::DrawStats stats;
            raster::ReferenceRasterizer{}.draw(cow, shader, settings, reference, stats);
            raster::TiledRasterizer(2).draw(cow, shader, settings, tiled, stats);
            EXPECT_TRUE(same_bits(reference, tiled)) << samples << " samples";
            // Three sub-ranges, the last running past the end (clipped to the mesh).
            const std::uint32_t n = std::uint32_t(cow.triangle_count());
            for (const auto& [first, count] : {std::pair<std::uint32_t, std::uint32_t>{0, n / 3},
                                               {n / 3, n / 2},
                                               {n / 3 + n / 2, n}}) {
                raster::DrawSettings part = settings;
                part.first_triangle = first;
                part.triangle_count = count;
                raster::TiledRasterizer(2).draw(cow, shader, part, ranges, stats);
            }
            EXPECT_TRUE(same_bits(reference, ranges)) << samples << " samples, sub-ranges";
        }
}

} // namespace
} // namespace brougham
