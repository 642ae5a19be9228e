// What a valid scene parses to: docs/scene-format.md's defaults exactly, the three orientation
// forms, the composition order of a list, paths relative to the scene, and the non-unit
// quaternion warning (an error under --strict).

#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_parser.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <unistd.h>

namespace brougham {
namespace {

constexpr float degrees = std::numbers::pi_v<float> / 180.0f;

const std::string minimal_camera = "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\n";
const std::string minimal = minimal_camera + "[[object]]\nmesh = \"cube.obj\"\n";

Scene parse(const std::string& text, const std::filesystem::path& file = "scene.toml") {
    Diagnostics diagnostics;
    Scene scene = parse_scene_text(text, file, diagnostics);
    EXPECT_TRUE(diagnostics.warnings().empty()) << diagnostics.warnings().front();
    return scene;
}

// Equal as rotations to within float rounding (q and −q are the same rotation).
void expect_same_rotation(const Quaternion& a, const Quaternion& b, float tolerance = 1e-6f) {
    EXPECT_NEAR(std::abs(dot(a, b)), 1.0f, tolerance)
        << "(" << a.w << ", " << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.w << ", " << b.x
        << ", " << b.y << ", " << b.z << ")";
}

TEST(SceneParser, DefaultsAreTheDocumentedOnes) {
    const Scene scene = parse(minimal);
    EXPECT_EQ(scene.file, "scene.toml");
    EXPECT_EQ(scene.image.width, 640);
    EXPECT_EQ(scene.image.height, 360);
    EXPECT_EQ(scene.image.background, glm::vec3(0, 0, 0));
    EXPECT_EQ(scene.image.samples, 1);
    EXPECT_EQ(scene.image.exposure, 0.0f);

    EXPECT_EQ(scene.camera.position, glm::vec3(0, 0, 3));
    ASSERT_TRUE(scene.camera.target.has_value());
    EXPECT_EQ(*scene.camera.target, glm::vec3(0, 0, 0));
    EXPECT_EQ(scene.camera.up, glm::vec3(0, 1, 0));
    EXPECT_EQ(scene.camera.projection, Projection::perspective);
    EXPECT_FLOAT_EQ(scene.camera.fov_y, 45.0f * degrees);
    EXPECT_FLOAT_EQ(scene.camera.near, 0.1f);
    EXPECT_FLOAT_EQ(scene.camera.far, 100.0f);

    EXPECT_TRUE(scene.lights.empty());
    ASSERT_EQ(scene.objects.size(), 1u);
    const SceneObject& object = scene.objects[0];
    EXPECT_EQ(object.mesh, "cube.obj");
    EXPECT_EQ(object.where.to_string(), "scene.toml:4:1");
    EXPECT_EQ(object.mesh_where.to_string(), "scene.toml:5:8");
    EXPECT_EQ(object.transform.position, glm::vec3(0));
    EXPECT_EQ(object.transform.orientation, Quaternion::identity());
    EXPECT_EQ(object.transform.scale, glm::vec3(1));
    EXPECT_FALSE(object.fit);
    EXPECT_EQ(object.normals, NormalsMode::automatic);
    EXPECT_EQ(object.cull, CullMode::back);
    EXPECT_FALSE(object.material.shading || object.material.color || object.material.texture ||
                 object.material.specular || object.material.shininess || object.material.wrap);
    EXPECT_TRUE(object.keyframes.empty());
    EXPECT_FALSE(object.spin.has_value());
    EXPECT_FALSE(scene.animation.has_value());
    EXPECT_FALSE(scene.test.fail || scene.test.fail_percent || scene.test.hard_fail ||
                 scene.test.warn);
    EXPECT_TRUE(scene.test.frames.empty());
}

TEST(SceneParser, ReadsTheFormatsFullExample) {
    const Scene scene = parse(R"(
[image]
width = 960
height = 540
background = [0.02, 0.02, 0.03]
samples = 4
exposure = 0.5

[camera]
position = [0.0, 0.4, 3.0]
look_at  = [0.0, 0.3, 0.0]
up       = [0.0, 1.0, 0.0]
projection = "perspective"
fov_y    = 40.0
near     = 0.1
far      = 100.0

[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.3]
color = [1.0, 1.0, 1.0]
intensity = 2.0
shadows = true
shadow_map_size = 512

[[object]]
mesh = "meshes/spot.obj"
position = [1, 2, 3]
orientation = { axis = [0.0, 1.0, 0.0], angle = 30.0 }
scale = [1, 2, 3]
fit = true
normals = "smooth"
material = { shading = "blinn-phong", color = [0.8, 0.7, 0.6], specular = [0.5, 0.5, 0.5], shininess = 32 }
cull = "none"
)");
    EXPECT_EQ(scene.image.width, 960);
    EXPECT_EQ(scene.image.height, 540);
    EXPECT_EQ(scene.image.background, glm::vec3(0.02f, 0.02f, 0.03f));
    EXPECT_EQ(scene.image.samples, 4);
    EXPECT_EQ(scene.image.exposure, 0.5f);
    EXPECT_FLOAT_EQ(scene.camera.fov_y, 40.0f * degrees);
    ASSERT_EQ(scene.lights.size(), 1u);
    const Light& light = scene.lights[0];
    EXPECT_EQ(light.type, LightType::directional);
    EXPECT_NEAR(glm::length(light.direction), 1.0f, 1e-6f);
    EXPECT_NEAR(light.direction.y / light.direction.x, 2.0f, 1e-5f);
    EXPECT_EQ(light.intensity, 2.0f);
    EXPECT_TRUE(light.shadows);
    EXPECT_EQ(light.shadow_map_size, 512);
    EXPECT_EQ(light.where.to_string(), "scene.toml:18:1");

    const SceneObject& object = scene.objects.at(0);
    EXPECT_EQ(object.mesh, "meshes/spot.obj");
    EXPECT_EQ(object.transform.position, glm::vec3(1, 2, 3));
    expect_same_rotation(object.transform.orientation,
                         Quaternion::from_axis_angle({0, 1, 0}, 30 * degrees));
    EXPECT_EQ(object.transform.scale, glm::vec3(1, 2, 3));
    EXPECT_TRUE(object.fit);
    EXPECT_EQ(object.normals, NormalsMode::smooth);
    EXPECT_EQ(object.cull, CullMode::none);
    EXPECT_EQ(object.material.shading, "blinn-phong");
    EXPECT_EQ(object.material.color, glm::vec3(0.8f, 0.7f, 0.6f));
    EXPECT_EQ(object.material.specular, glm::vec3(0.5f));
    EXPECT_EQ(object.material.shininess, 32.0f);
}

TEST(SceneParser, MaterialWrapIsRepeatOrClamp) {
    for (const auto& [text, wrap] :
         {std::pair{"repeat", WrapMode::repeat}, std::pair{"clamp", WrapMode::clamp}}) {
        const Scene scene = parse(minimal_camera + "[[object]]\nmesh = \"m.obj\"\n" +
                                  "material = { wrap = \"" + text + "\" }\n");
        EXPECT_EQ(scene.objects.at(0).material.wrap, wrap) << text;
    }
}

TEST(SceneParser, AcceptsIntegersWhereFloatsAreExpected) {
    const Scene scene = parse(minimal_camera + "fov_y = 30\nnear = 1\nfar = 50\n" +
                              "[[object]]\nmesh = \"m.obj\"\nscale = 2\n");
    EXPECT_FLOAT_EQ(scene.camera.fov_y, 30 * degrees);
    EXPECT_EQ(scene.camera.near, 1.0f);
    EXPECT_EQ(scene.camera.far, 50.0f);
    EXPECT_EQ(scene.objects[0].transform.scale, glm::vec3(2));
}

TEST(SceneParser, OrthographicCameraWithOrientation) {
    const Scene scene = parse("[camera]\nposition = [0, 0, 5]\n"
                              "orientation = { axis = [0, 1, 0], angle = 90 }\n"
                              "projection = \"orthographic\"\northo_height = 4\n"
                              "[[object]]\nmesh = \"m.obj\"\n");
    EXPECT_EQ(scene.camera.projection, Projection::orthographic);
    EXPECT_EQ(scene.camera.ortho_height, 4.0f);
    EXPECT_FALSE(scene.camera.target.has_value());
    expect_same_rotation(scene.camera.orientation,
                         Quaternion::from_axis_angle({0, 1, 0}, 90 * degrees));
}

TEST(SceneParser, ThreeOrientationFormsGiveTheSameQuaternion) {
    const std::string head = minimal_camera + "[[object]]\nmesh = \"m.obj\"\norientation = ";
    const Quaternion by_axis =
        parse(head + "{ axis = [0, 1, 0], angle = 30 }\n").objects[0].transform.orientation;
    const Quaternion by_quaternion =
        parse(head + "{ quaternion = [0.9659258, 0.0, 0.2588190, 0.0] }\n")
            .objects[0]
            .transform.orientation;
    // 30° about y as two steps of 10° and 20°.
    const Quaternion by_list =
        parse(head + "[{ axis = [0, 1, 0], angle = 10 }, { axis = [0, 2, 0], angle = 20 }]\n")
            .objects[0]
            .transform.orientation;
    expect_same_rotation(by_axis, Quaternion::from_axis_angle({0, 1, 0}, 30 * degrees));
    expect_same_rotation(by_quaternion, by_axis);
    expect_same_rotation(by_list, by_axis);
    EXPECT_NEAR(by_list.norm2(), 1.0f, 1e-6f);
}

TEST(SceneParser, OrientationListComposesAsLocalTimesTotal) {
    const Scene scene = parse(minimal_camera + "[[object]]\nmesh = \"m.obj\"\n" +
                              "orientation = [{ axis = [1, 0, 0], angle = -90 }, "
                              "{ axis = [0, 1, 0], angle = 30 }]\n");
    const Quaternion first = Quaternion::from_axis_angle({1, 0, 0}, -90 * degrees);
    const Quaternion second = Quaternion::from_axis_angle({0, 1, 0}, 30 * degrees);
    const Quaternion total = scene.objects[0].transform.orientation;
    expect_same_rotation(total, second * first);             // total = local * total, in list order
    EXPECT_LT(std::abs(dot(total, first * second)), 0.999f); // the other order differs
    // The first step applies first: object +y goes to world +z (x by −90°), then about world y.
    const glm::vec3 y = total.rotate({0, 1, 0});
    const glm::vec3 expected = second.rotate(first.rotate({0, 1, 0}));
    EXPECT_NEAR(glm::length(y - expected), 0.0f, 1e-6f);
}

TEST(SceneParser, PathsAreRelativeToTheScene) {
    const std::string text = minimal_camera + "[[object]]\nmesh = \"../meshes/spot.obj\"\n" +
                             "material = { texture = \"textures/spot.png\" }\n" +
                             "[[object]]\nmesh = \"/abs/cube.obj\"\n";
    const Scene scene = parse(text, "/data/scenes/show.toml");
    EXPECT_EQ(scene.objects[0].mesh, std::filesystem::path("/data/meshes/spot.obj"));
    EXPECT_EQ(scene.objects[0].material.texture,
              std::filesystem::path("/data/scenes/textures/spot.png"));
    EXPECT_EQ(scene.objects[1].mesh, std::filesystem::path("/abs/cube.obj"));
    EXPECT_EQ(scene.objects[0].mesh_where.to_string(), "/data/scenes/show.toml:5:8");
    EXPECT_EQ(parse(minimal, "scenes/a.toml").objects[0].mesh,
              std::filesystem::path("scenes/cube.obj"));
}

TEST(SceneParser, NonUnitQuaternionWarnsAndIsNormalized) {
    const std::string text = minimal + "orientation = { quaternion = [0, 0, 2, 0] }\n";
    Diagnostics diagnostics;
    const Scene scene = parse_scene_text(text, "scene.toml", diagnostics);
    ASSERT_EQ(diagnostics.warnings().size(), 1u);
    EXPECT_EQ(diagnostics.warnings()[0],
              "scene.toml:6:30: object.0.orientation.quaternion: length 2 is not 1 (off by more "
              "than 1e-3); normalized");
    EXPECT_EQ(scene.objects[0].transform.orientation, (Quaternion{0, 0, 1, 0}));
}

TEST(SceneParser, NearlyUnitQuaternionIsNormalizedSilently) {
    const Scene scene = parse(minimal + "orientation = { quaternion = [1.0005, 0, 0, 0] }\n");
    EXPECT_EQ(scene.objects[0].transform.orientation, Quaternion::identity());
}

TEST(SceneParser, NonUnitQuaternionIsAnErrorUnderStrict) {
    Diagnostics strict(true);
    try {
        parse_scene_text(minimal + "orientation = { quaternion = [0, 0, 2, 0] }\n", "scene.toml",
                         strict);
        FAIL() << "no error under strict";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()),
                  "scene.toml:6:30: object.0.orientation.quaternion: length 2 is not 1 (off by "
                  "more than 1e-3); normalized (an error under --strict)");
    }
}

TEST(SceneParser, LightsOfEachType) {
    const Scene scene =
        parse(minimal + "[[light]]\ntype = \"point\"\nposition = [1, 2, 3]\n" +
              "intensity = 0\n[[light]]\ntype = \"ambient\"\ncolor = [0.1, 0.2, 0.3]\n" +
              "[[light]]\ndirection = [0, 0, -5]\n");
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].type, LightType::point);
    EXPECT_EQ(scene.lights[0].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(scene.lights[0].intensity, 0.0f);
    EXPECT_EQ(scene.lights[1].type, LightType::ambient);
    EXPECT_EQ(scene.lights[1].color, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(scene.lights[2].type, LightType::directional);
    EXPECT_EQ(scene.lights[2].direction, glm::vec3(0, 0, -1));
}

TEST(SceneParser, AnimationKeyframesSpinAndTest) {
    const Scene scene = parse(minimal_camera + R"(
[animation]
fps = 30
frames = 60

[[object]]
mesh = "m.obj"
spin = { axis = [0, 2, 0], degrees_per_second = 90 }

[[object]]
mesh = "m.obj"
[[object.keyframe]]
time = 0
orientation = { axis = [0, 1, 0], angle = 0 }
[[object.keyframe]]
time = 1.5
position = [1, 0, 0]
scale = 2

[test]
fail = 0.01    # antialiased edges
fail_percent = 0.5
hard_fail = 0.1
warn = 0.005
frames = [0, 59]
)");
    ASSERT_TRUE(scene.animation.has_value());
    EXPECT_EQ(scene.animation->fps, 30.0);
    EXPECT_EQ(scene.animation->frames, 60);
    ASSERT_TRUE(scene.objects[0].spin.has_value());
    EXPECT_EQ(scene.objects[0].spin->axis, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(scene.objects[0].spin->radians_per_second, 90 * degrees);
    const auto& keys = scene.objects[1].keyframes;
    ASSERT_EQ(keys.size(), 2u);
    EXPECT_EQ(keys[0].time, 0.0);
    EXPECT_TRUE(keys[0].orientation && !keys[0].position && !keys[0].scale);
    EXPECT_EQ(keys[1].time, 1.5);
    EXPECT_EQ(keys[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(keys[1].scale, glm::vec3(2));
    EXPECT_EQ(keys[1].where.to_string(), "scene.toml:18:1");
    EXPECT_EQ(scene.test.fail, 0.01);
    EXPECT_EQ(scene.test.fail_percent, 0.5);
    EXPECT_EQ(scene.test.hard_fail, 0.1);
    EXPECT_EQ(scene.test.warn, 0.005);
    EXPECT_EQ(scene.test.frames, (std::vector<int>{0, 59}));
}

TEST(SceneParser, ReadsAFileAndNamesItInMessages) {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("brougham_scene_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const std::filesystem::path file = folder / "bad.toml";
    std::ofstream(file) << minimal_camera << "near = -1\n";
    Diagnostics diagnostics;
    try {
        parse_scene_file(file, diagnostics);
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()),
                  file.string() + ":4:8: camera.near: must be > 0 and < far (got -1)");
    }
    std::filesystem::remove_all(folder);
    EXPECT_THROW(parse_scene_file(folder / "missing.toml", diagnostics), Error);
}

} // namespace
} // namespace brougham
