// One object posed three ways — { axis, angle }, the equivalent { quaternion }, and a list of
// rotations composing to the same orientation — renders the same image, up to the last-bit
// rounding of the matrices moving a snapped vertex (at most 0.01 % of pixels).

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/image/srgb.hpp"
#include "brougham/math/quaternion.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"

using namespace brougham;

namespace {

const std::string torus = std::string(BROUGHAM_SOURCE_DIR) + "/scenes/meshes/torus.obj";

Framebuffer render(const std::string& orientation) {
    const std::string text = "[image]\nwidth = 320\nheight = 180\n"
                             "[camera]\nposition = [0, 0.5, 3]\nlook_at = [0, 0, 0]\n"
                             "[[light]]\ntype = \"directional\"\ndirection = [-0.4, -1, -0.6]\n"
                             "[[object]]\nmesh = \"" +
                             torus + "\"\norientation = " + orientation + "\n";
    Diagnostics diagnostics;
    const Scene scene = parse_scene_text(text, "orientation.toml", diagnostics);
    MeshCache cache;
    const SceneAssets assets = load_scene_assets(scene, cache, diagnostics);
    Framebuffer fb = make_framebuffer(scene);
    raster::DrawStats stats;
    render_scene(scene, assets, {}, fb, stats);
    return fb;
}

// Pixels whose 8-bit sRGB colour (what the PNG holds) differs. Float colours differ in the
// last bit almost everywhere, since the three forms give matrices a rounding apart.
double differing_percent(const Framebuffer& a, const Framebuffer& b) {
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.colors().size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (encode_srgb(a.colors()[i][c]) != encode_srgb(b.colors()[i][c])) {
                ++differ;
                break;
            }
    return 100.0 * double(differ) / double(a.colors().size());
}

} // namespace

TEST(OrientationForms, AxisAngleQuaternionAndListRenderTheSameImage) {
    // 90° about x, then 60° about y (world axes): q = q_y(60°) · q_x(90°).
    const Quaternion qx = Quaternion::from_axis_angle({1, 0, 0}, float(M_PI / 2));
    const Quaternion qy = Quaternion::from_axis_angle({0, 1, 0}, float(M_PI / 3));
    const Quaternion q = qy * qx;
    const float angle_deg = q.angle() * float(180.0 / M_PI);
    const glm::vec3 axis = q.axis();
    char axis_angle[160], quaternion[160];
    std::snprintf(axis_angle, sizeof axis_angle, "{ axis = [%.9g, %.9g, %.9g], angle = %.9g }",
                  axis.x, axis.y, axis.z, angle_deg);
    std::snprintf(quaternion, sizeof quaternion, "{ quaternion = [%.9g, %.9g, %.9g, %.9g] }", q.w,
                  q.x, q.y, q.z);
    const std::string list =
        "[ { axis = [1, 0, 0], angle = 90 }, { axis = [0, 1, 0], angle = 60 } ]";

    const Framebuffer by_axis_angle = render(axis_angle);
    const Framebuffer by_quaternion = render(quaternion);
    const Framebuffer by_list = render(list);
    EXPECT_LE(differing_percent(by_axis_angle, by_quaternion), 0.01)
        << axis_angle << " vs " << quaternion;
    EXPECT_LE(differing_percent(by_axis_angle, by_list), 0.01) << axis_angle << " vs " << list;

    // And the pose matters: the list in the other order is a different picture.
    const Framebuffer reversed =
        render("[ { axis = [0, 1, 0], angle = 60 }, { axis = [1, 0, 0], angle = 90 } ]");
    EXPECT_GT(differing_percent(by_list, reversed), 1.0);
}
