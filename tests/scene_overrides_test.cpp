// `--set key.path=value` (docs/scene-format.md, "Overrides"): overrides change the document
// before validation, so they are checked like the file's own values, and their messages are
// located at the override's text.

#include "brougham/scene/scene.hpp"

#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/core/nearest_key.hpp"
#include "brougham/scene/scene_parser.hpp"

namespace brougham {
namespace {

constexpr float degrees = std::numbers::pi_v<float> / 180.0f;

const std::string scene_text = R"([camera]
position = [0, 0, 3]
look_at = [0, 0, 0]
fov_y = 40

[[object]]
mesh = "cube.obj"
orientation = { axis = [0, 1, 0], angle = 30 }
)";

Scene parse_with(const std::vector<std::string>& overrides) {
    Diagnostics diagnostics;
    return parse_scene_text(scene_text, "scene.toml", diagnostics, overrides);
}

std::string error_with(const std::vector<std::string>& overrides) {
    try {
        parse_with(overrides);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

TEST(SceneOverrides, ReplaceValuesInTablesAndArrays) {
    const Scene scene =
        parse_with({"camera.fov_y=30", "object.0.orientation.angle=45", "image.width=320",
                    "camera.projection=\"orthographic\"", "camera.ortho_height = 3"});
    EXPECT_FLOAT_EQ(scene.camera.fov_y, 30 * degrees);
    EXPECT_EQ(scene.image.width, 320);
    EXPECT_EQ(scene.image.height, 360);
    EXPECT_EQ(scene.camera.projection, Projection::orthographic);
    EXPECT_EQ(scene.camera.ortho_height, 3.0f);
    EXPECT_NEAR(std::abs(dot(scene.objects[0].transform.orientation,
                             Quaternion::from_axis_angle({0, 1, 0}, 45 * degrees))),
                1.0f, 1e-6f);
}

TEST(SceneOverrides, LaterOverridesWin) {
    EXPECT_EQ(parse_with({"image.width=320", "image.width=100"}).image.width, 100);
}

TEST(SceneOverrides, TakeAnyTomlValue) {
    const Scene scene = parse_with({"object.0.orientation={ quaternion = [0, 1, 0, 0] }",
                                    "object.0.position=[1, 2, 3]", "test.fail=0.01"});
    EXPECT_EQ(scene.objects[0].transform.orientation, (Quaternion{0, 1, 0, 0}));
    EXPECT_EQ(scene.objects[0].transform.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(scene.test.fail, 0.01);
}

TEST(SceneOverrides, IndexEqualToTheSizeAppends) {
    const Scene scene = parse_with({"object.1.mesh=\"sphere.obj\"", "light.0.intensity=3"});
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[1].mesh, "sphere.obj");
    EXPECT_EQ(scene.objects[1].mesh_where.to_string(), "--set object.1.mesh=\"sphere.obj\"");
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].intensity, 3.0f);
}

TEST(SceneOverrides, ValidationErrorsAreLocatedAtTheOverride) {
    EXPECT_EQ(error_with({"camera.fov_y=200"}),
              "--set camera.fov_y=200: camera.fov_y: must be in (0, 180) degrees (got 200)");
    EXPECT_EQ(error_with({"object.0.orientation.axis=[0, 0, 0]"}),
              "--set object.0.orientation.axis=[0, 0, 0]: object.0.orientation.axis: must not be "
              "zero");
    EXPECT_EQ(error_with({"camera.fovy=30"}),
              "--set camera.fovy=30: unknown key 'fovy' in [camera] (did you mean 'fov_y'?)");
    EXPECT_EQ(error_with({"object.1.position=[0, 0, 0]"}),
              "--set object.1.position=[0, 0, 0]: object.1: missing required key 'mesh'");
    EXPECT_EQ(error_with({"camera.far=0.01"}),
              "--set camera.far=0.01: camera.far: must be > near (got 0.01, near = 0.1)");
}

TEST(SceneOverrides, MalformedOverridesAreLocated) {
    EXPECT_EQ(error_with({"camera.fov_y=abc"}),
              "--set camera.fov_y=abc: camera.fov_y: the value is not TOML (strings need quotes: "
              "camera.fov_y='\"text\"')");
    EXPECT_EQ(error_with({"camera.fov_y"}),
              "--set camera.fov_y: expected key.path=value (e.g. camera.fov_y=30)");
    EXPECT_EQ(error_with({"camera..fov_y=1"}),
              "--set camera..fov_y=1: 'camera..fov_y' is not a key path (dotted keys of letters, "
              "digits, '_' and '-', array indices from 0)");
    EXPECT_EQ(error_with({"object.3.mesh=\"a.obj\""}),
              "--set object.3.mesh=\"a.obj\": object has 1 entries: index 3 is out of range (1 "
              "appends one)");
    EXPECT_EQ(error_with({"object.first.mesh=\"a.obj\""}),
              "--set object.first.mesh=\"a.obj\": object is an array: 'first' is not an index (0, "
              "1, …)");
    EXPECT_EQ(error_with({"camera.fov_y.x=1"}),
              "--set camera.fov_y.x=1: camera.fov_y is an integer, not a table or an array");
    EXPECT_EQ(error_with({"image.width=1\nheight = 2"}),
              "--set image.width=1\nheight = 2: image.width: expected one TOML value after '='");
}

TEST(SceneOverrides, FileErrorsKeepTheirFileLocation) {
    // An override elsewhere does not move the location of the file's own mistakes.
    Diagnostics diagnostics;
    const std::vector<std::string> overrides = {"image.width=320"};
    try {
        parse_scene_text(scene_text + "scale = 0\n", "scene.toml", diagnostics, overrides);
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()),
                  "scene.toml:9:9: object.0.scale: must not be zero (got 0)");
    }
}

TEST(SceneNearestKey, EditDistanceCountsSwapsAsOne) {
    EXPECT_EQ(edit_distance("positon", "position"), 1u);
    EXPECT_EQ(edit_distance("lenght", "length"), 1u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(SceneNearestKey, SuggestsOnlyPlausibleTypos) {
    const std::string_view known[] = {"position", "orientation", "scale", "fov_y"};
    EXPECT_EQ(nearest_key("positon", known), "position");
    EXPECT_EQ(nearest_key("fov", known), "fov_y");
    EXPECT_EQ(nearest_key("orientaton", known), "orientation");
    EXPECT_FALSE(nearest_key("zoom", known).has_value());
    EXPECT_FALSE(nearest_key("x", known).has_value());
    EXPECT_FALSE(nearest_key("", known).has_value());
}

} // namespace
} // namespace brougham
