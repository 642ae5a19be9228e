// Malformed scenes, one per row, each with the exact message parse_scene_text must throw:
// "<file>:<line>:<col>: <key>: <what>" (docs/scene-format.md, "Errors"). The scenes are
// written out in full so each row's line and column can be checked by eye.

#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_parser.hpp"

#include <ostream>
#include <string>

#include <gtest/gtest.h>

namespace brougham {
namespace {

struct MalformedScene {
    const char* name; // the test's name
    const char* text;
    const char* message; // the exact what()
};

std::ostream& operator<<(std::ostream& out, const MalformedScene& scene) {
    return out << scene.name;
}

// A valid scene's tail, for rows whose defect is above it: lines 1–3 of each row are its own.
#define OBJECT "[[object]]\nmesh = \"cube.obj\"\n"
#define CAMERA "[camera]\nposition = [0, 0, 3]\nlook_at = [0, 0, 0]\n"

const MalformedScene malformed_scenes[] = {
    // TOML syntax: toml++'s own message, at its location.
    {"SyntaxUnclosedHeader", "[camera\nposition = [0, 0, 3]\n",
     "scene.toml:1:8: Error while parsing table header: expected ']', saw '\\n'"},
    {"SyntaxDuplicateKey", CAMERA "position = [1, 1, 1]\n" OBJECT,
     "scene.toml:4:12: Error while parsing key-value pair: cannot redefine existing array "
     "'position'"},
    {"SyntaxUnterminatedArray", CAMERA "up = [0, 1, 0\n" OBJECT,
     "scene.toml:5:1: Error while parsing array: expected comma or closing ']', saw '['"},
    {"SyntaxBareString", CAMERA "projection = perspective\n" OBJECT,
     "scene.toml:4:14: Error while parsing value: could not determine value type"},

    // Unknown keys, with the nearest known key or the list of known ones.
    {"UnknownKeySuggestsNearest", CAMERA OBJECT "positon = [0, 0, 0]\n",
     "scene.toml:6:1: unknown key 'positon' in [[object]] (did you mean 'position'?)"},
    {"UnknownTopLevelTable", CAMERA OBJECT "[objects]\nmesh = \"a.obj\"\n",
     "scene.toml:6:2: unknown key 'objects' at the top level (did you mean 'object'?)"},
    {"UnknownKeyListsKnownOnes", CAMERA "zoom = 2\n" OBJECT,
     "scene.toml:4:1: unknown key 'zoom' in [camera] (known keys: position, look_at, orientation, "
     "up, projection, fov_y, ortho_height, near, far)"},
    {"UnknownKeyInOrientation", CAMERA OBJECT "orientation = { axes = [0, 1, 0], angle = 30 }\n",
     "scene.toml:6:17: unknown key 'axes' in object.0.orientation (did you mean 'axis'?)"},
    {"UnknownKeyInMaterial", CAMERA OBJECT "material = { colour = [1, 0, 0] }\n",
     "scene.toml:6:14: unknown key 'colour' in object.0.material (did you mean 'color'?)"},

    // Wrong types and shapes.
    {"VectorIsAString", "[camera]\nposition = \"here\"\nlook_at = [0, 0, 0]\n" OBJECT,
     "scene.toml:2:12: camera.position: expected an array of 3 numbers (got a string)"},
    {"VectorTooShort", "[camera]\nposition = [0, 0]\nlook_at = [0, 0, 0]\n" OBJECT,
     "scene.toml:2:12: camera.position: expected an array of 3 numbers (got 2 elements)"},
    {"VectorElementNotANumber", "[camera]\nposition = [0, 0, 3]\nlook_at = [0, \"y\", 0]\n" OBJECT,
     "scene.toml:3:15: camera.look_at: expected an array of 3 numbers (element 1 is a string)"},
    {"WidthIsAFloat", "[image]\nwidth = 640.5\n" CAMERA OBJECT,
     "scene.toml:2:9: image.width: expected an integer (got a float)"},
    {"MeshIsANumber", CAMERA "[[object]]\nmesh = 3\n",
     "scene.toml:5:8: object.0.mesh: expected a string (got an integer)"},
    {"FitIsAString", CAMERA OBJECT "fit = \"yes\"\n",
     "scene.toml:6:7: object.0.fit: expected true or false (got a string)"},
    {"ObjectAsSingleTable", CAMERA "[object]\nmesh = \"cube.obj\"\n",
     "scene.toml:4:1: object: expected [[object]] tables (got a table; write [[object]], not "
     "[object])"},
    {"MaterialNotATable", CAMERA OBJECT "material = \"red\"\n",
     "scene.toml:6:12: object.0.material: expected a table { shading, color, texture, specular, "
     "shininess, wrap } (got a string)"},
    {"OrientationIsANumber", CAMERA OBJECT "orientation = 30\n",
     "scene.toml:6:15: object.0.orientation: expected { axis = [x, y, z], angle = degrees }, { "
     "quaternion = [w, x, y, z] } or an array of them (got an integer)"},
    {"OrientationListElementNotATable",
     CAMERA OBJECT "orientation = [{ axis = [1, 0, 0], angle = 90 }, 5]\n",
     "scene.toml:6:50: object.0.orientation.1: expected { axis, angle } or { quaternion } (got an "
     "integer)"},

    // Values that cannot mean anything.
    {"NaNPosition", CAMERA OBJECT "position = [0, nan, 0]\n",
     "scene.toml:6:16: object.0.position: must be finite (got nan)"},
    {"InfiniteExposure", "[image]\nexposure = inf\n" CAMERA OBJECT,
     "scene.toml:2:12: image.exposure: must be finite (got inf)"},
    {"NumberBeyondFloat", CAMERA OBJECT "position = [1e300, 0, 0]\n",
     "scene.toml:6:13: object.0.position: is beyond the float range (got 1e+300)"},
    {"ZeroQuaternion", CAMERA OBJECT "orientation = { quaternion = [0, 0, 0, 0] }\n",
     "scene.toml:6:30: object.0.orientation.quaternion: must not be zero (a rotation has length "
     "1)"},
    {"ShortQuaternion", CAMERA OBJECT "orientation = { quaternion = [1, 0, 0] }\n",
     "scene.toml:6:30: object.0.orientation.quaternion: expected an array of 4 numbers [w, x, y, "
     "z] (got 3 elements)"},
    {"ZeroAxis", CAMERA OBJECT "orientation = { axis = [0, 0, 0], angle = 30 }\n",
     "scene.toml:6:24: object.0.orientation.axis: must not be zero"},
    {"NaNAxis", CAMERA OBJECT "orientation = { axis = [nan, 1, 0], angle = 30 }\n",
     "scene.toml:6:25: object.0.orientation.axis: must be finite (got nan)"},
    {"AxisWithoutAngle", CAMERA OBJECT "orientation = { axis = [0, 1, 0] }\n",
     "scene.toml:6:15: object.0.orientation: missing 'angle' (degrees) next to 'axis'"},
    {"AxisAndQuaternion",
     CAMERA OBJECT "orientation = { axis = [0, 1, 0], angle = 3, quaternion = [1, 0, 0, 0] }\n",
     "scene.toml:6:59: object.0.orientation.quaternion: give either axis and angle or quaternion, "
     "not both"},
    {"ZeroScale", CAMERA OBJECT "scale = 0\n",
     "scene.toml:6:9: object.0.scale: must not be zero (got 0)"},
    {"ZeroScaleComponent", CAMERA OBJECT "scale = [1, 0, 1]\n",
     "scene.toml:6:13: object.0.scale: components must not be zero (got [1, 0, 1])"},
    {"ZeroWidth", "[image]\nwidth = 0\n" CAMERA OBJECT,
     "scene.toml:2:9: image.width: must be between 1 and 16384 (got 0)"},
    {"HeightBeyondLimit", "[image]\nheight = 20000\n" CAMERA OBJECT,
     "scene.toml:2:10: image.height: must be between 1 and 16384 (got 20000)"},
    {"TwoSamples", "[image]\nsamples = 2\n" CAMERA OBJECT,
     "scene.toml:2:11: image.samples: must be 1 or 4 (got 2)"},
    {"NegativeBackground", "[image]\nbackground = [0, -0.5, 0]\n" CAMERA OBJECT,
     "scene.toml:2:18: image.background: components must be >= 0 (got -0.5)"},
    {"ZeroNear", CAMERA "near = 0\n" OBJECT,
     "scene.toml:4:8: camera.near: must be > 0 and < far (got 0)"},
    {"NearBeyondFar", CAMERA "near = 10\nfar = 5\n" OBJECT,
     "scene.toml:4:8: camera.near: must be > 0 and < far (got 10, far = 5)"},
    {"FarBelowDefaultNear", CAMERA "far = 0.05\n" OBJECT,
     "scene.toml:4:7: camera.far: must be > near (got 0.05, near = 0.1)"},
    {"ZeroFov", CAMERA "fov_y = 0\n" OBJECT,
     "scene.toml:4:9: camera.fov_y: must be in (0, 180) degrees (got 0)"},
    {"StraightFov", CAMERA "fov_y = 180\n" OBJECT,
     "scene.toml:4:9: camera.fov_y: must be in (0, 180) degrees (got 180)"},
    {"ZeroOrthoHeight", CAMERA "projection = \"orthographic\"\northo_height = 0\n" OBJECT,
     "scene.toml:5:16: camera.ortho_height: must be > 0 (got 0)"},
    {"CameraLooksAtItself", "[camera]\nposition = [1, 2, 3]\nlook_at = [1, 2, 3]\n" OBJECT,
     "scene.toml:3:11: camera.look_at: equals camera.position [1, 2, 3] (the camera must look "
     "somewhere)"},
    {"UpParallelToView", CAMERA "up = [0, 0, -2]\n" OBJECT,
     "scene.toml:4:6: camera.up: is parallel to the view direction (look_at - position)"},
    {"DefaultUpParallelToView", "[camera]\nposition = [0, 5, 0]\nlook_at = [0, 0, 0]\n" OBJECT,
     "scene.toml:3:11: camera.look_at: the view direction is parallel to the default up [0, 1, "
     "0] (set camera.up)"},
    {"LookAtAndOrientation", CAMERA "orientation = { axis = [0, 1, 0], angle = 30 }\n" OBJECT,
     "scene.toml:4:15: camera.orientation: give either look_at or orientation, not both"},

    // Unknown enum values suggest the nearest allowed one, else list them all.
    {"UnknownProjection", CAMERA "projection = \"fisheye\"\n" OBJECT,
     "scene.toml:4:14: camera.projection: unknown value 'fisheye' (expected one of: perspective, "
     "orthographic)"},
    {"UnknownCull", CAMERA OBJECT "cull = \"both\"\n",
     "scene.toml:6:8: object.0.cull: unknown value 'both' (expected one of: back, front, none)"},
    {"UnknownNormals", CAMERA OBJECT "normals = \"vertex\"\n",
     "scene.toml:6:11: object.0.normals: unknown value 'vertex' (expected one of: auto, file, "
     "flat, smooth)"},
    {"UnknownShading", CAMERA OBJECT "material = { shading = \"phong\" }\n",
     "scene.toml:6:24: object.0.material.shading: unknown value 'phong' (expected one of: unlit, "
     "lambert, blinn-phong, blinn_phong, normals)"},
    {"UnknownShadingSuggestsNearest", CAMERA OBJECT "material = { shading = \"lamber\" }\n",
     "scene.toml:6:24: object.0.material.shading: unknown value 'lamber' (did you mean "
     "'lambert'?)"},
    {"UnknownCullSuggestsNearest", CAMERA OBJECT "cull = \"bakc\"\n",
     "scene.toml:6:8: object.0.cull: unknown value 'bakc' (did you mean 'back'?)"},
    {"ParameterNoBuiltInShaderHas",
     CAMERA OBJECT "material = { shading = \"lambert\", bands = 4 }\n",
     "scene.toml:6:35: unknown key 'bands' in object.0.material (known keys: shading, color, "
     "texture, specular, shininess, wrap)"},
    {"UnknownWrap", CAMERA OBJECT "material = { wrap = \"mirror\" }\n",
     "scene.toml:6:21: object.0.material.wrap: unknown value 'mirror' (expected one of: repeat, "
     "clamp)"},
    {"WrapNotAString", CAMERA OBJECT "material = { wrap = true }\n",
     "scene.toml:6:21: object.0.material.wrap: expected a string, one of: repeat, clamp (got a "
     "boolean)"},
    {"UnknownLightType", CAMERA OBJECT "[[light]]\ntype = \"spot\"\n",
     "scene.toml:7:8: light.0.type: unknown value 'spot' (expected one of: directional, point, "
     "ambient)"},

    // What is required.
    {"NoCamera", OBJECT, "scene.toml:1:1: missing required table [camera]"},
    {"CameraWithoutPosition", "[camera]\nlook_at = [0, 0, 0]\n" OBJECT,
     "scene.toml:1:1: camera: missing required key 'position'"},
    {"CameraWithoutLookAt", "[camera]\nposition = [0, 0, 3]\n" OBJECT,
     "scene.toml:1:1: camera: missing required key 'look_at' (or 'orientation')"},
    {"NoObject", CAMERA,
     "scene.toml:1:1: missing required [[object]] (a scene draws at least one)"},
    {"ObjectWithoutMesh", CAMERA "[[object]]\nposition = [0, 0, 0]\n",
     "scene.toml:4:1: object.0: missing required key 'mesh'"},
    {"EmptyMesh", CAMERA "[[object]]\nmesh = \"\"\n",
     "scene.toml:5:8: object.0.mesh: must not be empty (it names a file)"},

    // Lights.
    {"NegativeIntensity", CAMERA OBJECT "[[light]]\nintensity = -1\n",
     "scene.toml:7:13: light.0.intensity: must be >= 0 (got -1)"},
    {"ZeroDirection", CAMERA OBJECT "[[light]]\ndirection = [0, 0, 0]\n",
     "scene.toml:7:13: light.0.direction: must not be zero"},
    {"PointLightWithDirection",
     CAMERA OBJECT "[[light]]\ntype = \"point\"\nposition = [0, 1, 0]\ndirection = [0, -1, 0]\n",
     "scene.toml:9:13: light.0.direction: only a directional light has a direction"},
    {"ShadowsOnAPointLight",
     CAMERA OBJECT "[[light]]\ntype = \"point\"\nposition = [0, 1, 0]\nshadows = true\n",
     "scene.toml:9:11: light.0.shadows: only directional lights cast shadows"},
    {"ShadowMapSizeWithoutShadows", CAMERA OBJECT "[[light]]\nshadow_map_size = 1024\n",
     "scene.toml:7:19: light.0.shadow_map_size: needs shadows = true"},
    {"ShadowMapSizeTooLarge", CAMERA OBJECT "[[light]]\nshadows = true\nshadow_map_size = 8192\n",
     "scene.toml:8:19: light.0.shadow_map_size: must be between 16 and 4096 (got 8192)"},

    // Animation and [test].
    {"KeyframesOutOfOrder",
     CAMERA OBJECT "[[object.keyframe]]\ntime = 1\n[[object.keyframe]]\ntime = 0.5\n",
     "scene.toml:9:8: object.0.keyframe.1.time: must be later than the previous keyframe's (got "
     "0.5 after 1)"},
    {"TestFrameBeyondAnimation",
     CAMERA OBJECT "[animation]\nframes = 10\n[test]\nframes = [0, 10]\n",
     "scene.toml:9:14: test.frames: frame 10 is outside the animation (0 to 9)"},
    {"TestFramesWithoutAnimation", CAMERA OBJECT "[test]\nframes = [0, 3]\n",
     "scene.toml:7:10: test.frames: the scene has no [animation] table (a still scene is "
     "checked at frame 0; leave out frames)"},
    {"TestFramesEmpty", CAMERA OBJECT "[animation]\nframes = 10\n[test]\nframes = []\n",
     "scene.toml:9:10: test.frames: lists no frames (leave it out to check frame 0)"},
    {"TestFrameListedTwice", CAMERA OBJECT "[animation]\nframes = 10\n[test]\nframes = [4, 0, 4]\n",
     "scene.toml:9:17: test.frames: frame 4 is listed twice"},
    {"TestFrameNegative", CAMERA OBJECT "[animation]\nframes = 10\n[test]\nframes = [-1]\n",
     "scene.toml:9:11: test.frames: frame -1 is outside the animation (0 to 9)"},
    {"UnknownKeyInKeyframe", CAMERA OBJECT "[[object.keyframe]]\ntime = 0\nangle = 3\n",
     "scene.toml:8:1: unknown key 'angle' in [[object.keyframe]] (known keys: time, position, "
     "orientation, scale)"},
    {"SpinWithoutAxis", CAMERA OBJECT "spin = { degrees_per_second = 90 }\n",
     "scene.toml:6:8: object.0.spin: missing required key 'axis'"},
    {"LightAsSingleTable", CAMERA OBJECT "[light]\nintensity = 1\n",
     "scene.toml:6:1: light: expected [[light]] tables (got a table; write [[light]], not "
     "[light])"},
    {"ZeroFps", CAMERA OBJECT "[animation]\nfps = 0\n",
     "scene.toml:7:7: animation.fps: must be > 0 (got 0)"},
};

#undef OBJECT
#undef CAMERA

class SceneParserMalformed : public testing::TestWithParam<MalformedScene> {};

TEST_P(SceneParserMalformed, ThrowsTheExactLocatedMessage) {
    const MalformedScene& scene = GetParam();
    Diagnostics diagnostics;
    try {
        parse_scene_text(scene.text, "scene.toml", diagnostics);
        FAIL() << "parsed without an error:\n" << scene.text;
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()), scene.message) << scene.text;
    }
}

INSTANTIATE_TEST_SUITE_P(Scene, SceneParserMalformed, testing::ValuesIn(malformed_scenes),
                         [](const auto& row) { return std::string(row.param.name); });

TEST(SceneParserMalformedTable, HasAtLeastThirtyRows) {
    EXPECT_GE(std::size(malformed_scenes), 30u);
}

} // namespace
} // namespace brougham
