#pragma once
// A scene as the TOML file describes it (see docs/scene-format.md), validated.
//
// Every value here has been checked: finite numbers, unit orientations, positive sizes,
// near < far and so on. Angles are radians here (degrees in the file). Paths are absolute or
// relative to the current directory (the file's are resolved relative to the scene file).

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "brougham/assets/material.hpp"
#include "brougham/assets/mesh_normals.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/math/camera.hpp"
#include "brougham/math/transform.hpp"

namespace brougham {

struct ImageSettings {
    int width = 640;
    int height = 360;
    glm::vec3 background{0, 0, 0}; // linear RGB
    int samples = 1;               // 1 or 4
    float exposure = 0;            // stops, applied before the sRGB encode
};

enum class LightType { directional, point, ambient };

// Texels per side of a directional light's shadow map (`shadow_map_size`). The pass draws
// into a 1-sample framebuffer of that size (28 B per texel while it runs, the depths kept at
// 4 B per texel for the frame), so the maximum keeps it under half a GiB.
inline constexpr int default_shadow_map_size = 1024;
inline constexpr int min_shadow_map_size = 16;
inline constexpr int max_shadow_map_size = 4096;

struct Light {
    LightType type = LightType::directional;
    glm::vec3 direction{0, -1, 0}; // directional: the way the light travels (unit length)
    glm::vec3 position{0, 0, 0};   // point
    glm::vec3 color{1, 1, 1};      // linear RGB
    float intensity = 1;
    bool shadows = false; // directional only: cast shadows through a shadow map
    int shadow_map_size = default_shadow_map_size; // with shadows only
    FileLoc where;
};

enum class CullMode { back, front, none };

// `[animation]`: frame f (0-based) shows time f / fps seconds.
struct AnimationSettings {
    double fps = 24;
    int frames = 1;
};

// Longest accepted animation; it bounds `--frames` and `[test] frames`.
inline constexpr int max_animation_frames = 1'000'000;

// One `[[object.keyframe]]`. Each channel (position, orientation, scale) is interpolated over
// the keyframes that set it (lerp, slerp for orientation) and held before the first and after
// the last; a channel no keyframe sets keeps the object's own value.
struct Keyframe {
    double time = 0; // seconds, ≥ 0, strictly increasing along the object's keyframes
    std::optional<glm::vec3> position;
    std::optional<Quaternion> orientation; // unit length
    std::optional<glm::vec3> scale;        // no component zero
    FileLoc where;
};

// `spin = { axis, degrees_per_second }`: starting from the object's orientation, each frame
// applies the rotation of one frame's worth (about the world axis) with total = local * total,
// renormalizing when needed. Never combined with keyframes that set orientation.
struct Spin {
    glm::vec3 axis{0, 1, 0}; // unit length
    float radians_per_second = 0;
};

struct SceneObject {
    std::filesystem::path mesh; // resolved against the scene file's folder
    FileLoc where;              // of the [[object]] table (for messages)
    FileLoc mesh_where;         // of its `mesh` value
    Transform transform;
    bool fit = false; // centre the mesh and scale it into a unit sphere before the transform
    NormalsMode normals = NormalsMode::automatic;
    MaterialOverride material;
    CullMode cull = CullMode::back;
    std::vector<Keyframe> keyframes; // in time order; empty: static (or spinning)
    std::optional<Spin> spin;
};

// The file format of a scene's golden: what `check` writes for a missing one.
enum class GoldenFormat { png, exr };

// `[test]`: per-scene golden tolerances (unset: the compare defaults), the frames checked and
// the golden's format.
struct GoldenTolerances {
    std::optional<double> fail, fail_percent, hard_fail, warn;
    std::optional<double> z_tolerance, z_relative; // an EXR golden's Z channel
    std::vector<int> frames;
    GoldenFormat format = GoldenFormat::png;
};

struct Scene {
    std::filesystem::path file; // the scene file itself
    ImageSettings image;
    Camera camera;
    std::vector<Light> lights;
    std::vector<SceneObject> objects;
    GoldenTolerances test;
    std::optional<AnimationSettings> animation; // empty: a still image (frame 0 only)
};

} // namespace brougham
