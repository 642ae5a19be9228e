#include "brougham/scene/scene_parser.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <toml++/toml.h>

#include "brougham/core/file_ledger.hpp"
#include "brougham/image/image.hpp"
#include "scene/scene_objects.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_reader.hpp"
#include "scene/toml_text_guard.hpp"

// The scene format (docs/scene-format.md), section by section. Each reader checks
// its table's keys, reads each value through SceneReader (types, finiteness, locations) and then
// the value's own range, failing at the offending key.

namespace brougham {

namespace {

constexpr float degrees_to_radians = static_cast<float>(std::numbers::pi / 180.0);

ImageSettings read_image(const TableReader& root) {
    ImageSettings image;
    const auto table = root.subtable("image", "an [image] table");
    if (!table) return image;
    table->allow_only({"width", "height", "background", "samples", "exposure"});
    for (const std::string_view side : {"width", "height"}) {
        const std::optional<std::int64_t> pixels = table->integer(side);
        if (!pixels) continue;
        if (*pixels < 1 || *pixels > max_image_side)
            table->fail(side, "must be between 1 and " + std::to_string(max_image_side) + " (got " +
                                  std::to_string(*pixels) + ")");
        (side == "width" ? image.width : image.height) = static_cast<int>(*pixels);
    }
    image.background = table->color("background").value_or(image.background);
    if (const auto samples = table->integer("samples")) {
        if (*samples != 1 && *samples != 4)
            table->fail("samples", "must be 1 or 4 (got " + std::to_string(*samples) + ")");
        image.samples = static_cast<int>(*samples);
    }
    image.exposure = static_cast<float>(table->number("exposure").value_or(image.exposure));
    return image;
}

Camera read_camera(const TableReader& root) {
    const auto table = root.subtable("camera", "a [camera] table");
    if (!table) root.fail("missing required table [camera]");
    table->allow_only({"position", "look_at", "orientation", "up", "projection", "fov_y",
                       "ortho_height", "near", "far"});
    const glm::vec3 position =
        root.reader().vec3(table->require("position"), table->key("position"));

    // Pose: look_at (with up for the roll), or an orientation (which fixes the roll itself).
    Camera camera;
    if (table->has("orientation")) {
        if (table->has("look_at"))
            table->fail("orientation", "give either look_at or orientation, not both");
        if (table->has("up"))
            table->fail("up", "only applies with look_at (an orientation fixes the roll itself)");
        camera = Camera::from_orientation(position, *table->orientation("orientation"));
    } else {
        if (!table->has("look_at"))
            table->fail("missing required key 'look_at' (or 'orientation')");
        const glm::vec3 target = *table->vec3("look_at");
        const glm::vec3 up = table->vec3("up").value_or(glm::vec3(0, 1, 0));
        if (target == position)
            table->fail("look_at", "equals camera.position " + format_vec3(position) +
                                       " (the camera must look somewhere)");
        if (up == glm::vec3(0)) table->fail("up", "must not be zero");
        try {
            camera = Camera::look_at(position, target, up);
        } catch (const std::invalid_argument&) {
            if (table->has("up"))
                table->fail("up", "is parallel to the view direction (look_at - position)");
            table->fail("look_at", "the view direction is parallel to the default up [0, 1, 0] "
                                   "(set camera.up)");
        }
    }

    camera.projection =
        table
            ->choice<Projection>("projection", {{"perspective", Projection::perspective},
                                                {"orthographic", Projection::orthographic}})
            .value_or(Projection::perspective);
    const bool perspective = camera.projection == Projection::perspective;
    if (const auto fov_y = table->number("fov_y")) {
        if (!(*fov_y > 0 && *fov_y < 180))
            table->fail("fov_y", "must be in (0, 180) degrees (got " + format_number(*fov_y) + ")");
        if (!perspective) table->warn("fov_y", "is ignored by an orthographic camera");
        camera.fov_y = static_cast<float>(*fov_y) * degrees_to_radians;
    } else {
        camera.fov_y = 45.0f * degrees_to_radians;
    }
    if (const auto height = table->number("ortho_height")) {
        if (!(*height > 0))
            table->fail("ortho_height", "must be > 0 (got " + format_number(*height) + ")");
        if (perspective) table->warn("ortho_height", "is ignored by a perspective camera");
        camera.ortho_height = static_cast<float>(*height);
    }
    // Compare as floats: that is what the projection will divide by.
    camera.near = static_cast<float>(table->number("near").value_or(0.1));
    camera.far = static_cast<float>(table->number("far").value_or(100.0));
    if (!(camera.near > 0 && camera.near < camera.far)) {
        if (table->has("near"))
            table->fail("near",
                        "must be > 0 and < far (got " + format_number(camera.near) +
                            (camera.near > 0 ? ", far = " + format_number(camera.far) : "") + ")");
        table->fail("far", "must be > near (got " + format_number(camera.far) +
                               ", near = " + format_number(camera.near) + ")");
    }
    return camera;
}

std::vector<Light> read_lights(const TableReader& root) {
    std::vector<Light> lights;
    for (const TableReader& table : root.tables("light")) {
        table.allow_only(
            {"type", "direction", "position", "color", "intensity", "shadows", "shadow_map_size"});
        Light light;
        light.where = table.where();
        light.type = table
                         .choice<LightType>("type", {{"directional", LightType::directional},
                                                     {"point", LightType::point},
                                                     {"ambient", LightType::ambient}})
                         .value_or(LightType::directional);
        // Keys another type of light would use mean the type is not what the author thinks.
        const bool directional = light.type == LightType::directional;
        if (!directional && table.has("direction"))
            table.fail("direction", "only a directional light has a direction");
        if (light.type != LightType::point && table.has("position"))
            table.fail("position", "only a point light has a position");
        if (!directional && table.has("shadows"))
            table.fail("shadows", "only directional lights cast shadows");
        if (light.type == LightType::point && !table.has("position"))
            table.fail("a point light needs 'position'");
        if (const auto direction = table.vec3("direction")) {
            if (*direction == glm::vec3(0)) table.fail("direction", "must not be zero");
            light.direction = glm::normalize(*direction);
        }
        light.position = table.vec3("position").value_or(light.position);
        light.color = table.color("color").value_or(light.color);
        light.intensity = static_cast<float>(table.non_negative("intensity").value_or(1.0));
        light.shadows = table.boolean("shadows").value_or(false);
        if (const auto size = table.integer("shadow_map_size")) {
            if (!directional) table.fail("shadow_map_size", "only directional lights cast shadows");
            if (!light.shadows) table.fail("shadow_map_size", "needs shadows = true");
            if (*size < min_shadow_map_size || *size > max_shadow_map_size)
                table.fail("shadow_map_size", "must be between " +
                                                  std::to_string(min_shadow_map_size) + " and " +
                                                  std::to_string(max_shadow_map_size) + " (got " +
                                                  std::to_string(*size) + ")");
            light.shadow_map_size = static_cast<int>(*size);
        }
        lights.push_back(light);
    }
    return lights;
}

std::optional<AnimationSettings> read_animation(const TableReader& root) {
    const auto table = root.subtable("animation", "an [animation] table");
    if (!table) return std::nullopt;
    table->allow_only({"fps", "frames"});
    AnimationSettings animation;
    if (const auto fps = table->number("fps")) {
        if (!(*fps > 0)) table->fail("fps", "must be > 0 (got " + format_number(*fps) + ")");
        animation.fps = *fps;
    }
    if (const auto frames = table->integer("frames")) {
        if (*frames < 1 || *frames > max_animation_frames)
            table->fail("frames", "must be between 1 and " + std::to_string(max_animation_frames) +
                                      " (got " + std::to_string(*frames) + ")");
        animation.frames = static_cast<int>(*frames);
    }
    return animation;
}

GoldenTolerances read_test(const TableReader& root,
                           const std::optional<AnimationSettings>& animation) {
    GoldenTolerances test;
    const auto table = root.subtable("test", "a [test] table");
    if (!table) return test;
    table->allow_only({"fail", "fail_percent", "hard_fail", "warn", "z_tolerance", "z_relative",
                       "frames", "format"});
    test.fail = table->non_negative("fail");
    test.fail_percent = table->non_negative("fail_percent");
    if (test.fail_percent && *test.fail_percent > 100)
        table->fail("fail_percent",
                    "must be <= 100 (got " + format_number(*test.fail_percent) + ")");
    test.hard_fail = table->non_negative("hard_fail");
    test.warn = table->non_negative("warn");
    test.z_tolerance = table->non_negative("z_tolerance");
    test.z_relative = table->non_negative("z_relative");
    test.format = table
                      ->choice<GoldenFormat>(
                          "format", {{"png", GoldenFormat::png}, {"exr", GoldenFormat::exr}})
                      .value_or(GoldenFormat::png);
    if (const toml::node* node = table->find("frames")) {
        const toml::array* frames = node->as_array();
        if (!frames)
            table->fail("frames",
                        "expected an array of frame numbers (got " + toml_type_name(*node) + ")");
        // A still scene is checked at frame 0 without the key; an empty list or a frame listed
        // twice would compare nothing or one golden twice.
        if (!animation)
            table->fail("frames", "the scene has no [animation] table (a still scene is checked "
                                  "at frame 0; leave out frames)");
        if (frames->empty())
            table->fail("frames", "lists no frames (leave it out to check frame 0)");
        const int last = animation->frames - 1;
        for (const toml::node& element : *frames) {
            const std::int64_t frame = table->reader().integer(element, table->key("frames"));
            if (frame < 0 || frame > last)
                table->reader().fail(element, table->key("frames"),
                                     "frame " + std::to_string(frame) +
                                         " is outside the animation (0 to " + std::to_string(last) +
                                         ")");
            if (std::find(test.frames.begin(), test.frames.end(), frame) != test.frames.end())
                table->reader().fail(element, table->key("frames"),
                                     "frame " + std::to_string(frame) + " is listed twice");
            test.frames.push_back(static_cast<int>(frame));
        }
    }
    return test;
}

} // namespace

Scene parse_scene_text(std::string_view text, const std::filesystem::path& file,
                       Diagnostics& diagnostics, std::span<const std::string> overrides,
                       const ShaderCatalog& shaders) {
    const std::string name = file.string();
    text = strip_utf8_bom(text);
    if (text.size() > max_scene_file_bytes)
        throw Error(FileLoc{name}, "the scene is " + std::to_string(text.size()) +
                                       " bytes, more than brougham's " +
                                       std::to_string(max_scene_file_bytes) + " for a scene");
    if (const auto excess = first_excess_nesting(text))
        throw Error(FileLoc{name, excess->at.line, excess->at.column},
                    "nested more than " + std::to_string(max_toml_nesting) +
                        " levels deep (table headers, dotted keys, arrays and inline tables "
                        "count); brougham allows " +
                        std::to_string(max_toml_nesting));
    toml::table document;
    try {
        // The guarded order of src/scene/toml_text_guard.hpp: shadow, then the check, then the
        // text.
        (void)toml::parse(ascii_shadow(text), std::string_view(name));
        if (const auto at = first_non_ascii_outside_strings(text))
            throw Error(FileLoc{name, at->line, at->column},
                        "a non-ASCII character outside a string or comment (TOML allows them "
                        "only inside quotes or after #)");
        document = toml::parse(text, std::string_view(name));
    } catch (const toml::parse_error& error) {
        throw Error(FileLoc{name, static_cast<int>(error.source().begin.line),
                            static_cast<int>(error.source().begin.column)},
                    std::string(error.description()));
    }
    apply_scene_overrides(document, overrides);

    const SceneReader reader(name, diagnostics);
    const TableReader root(reader, document, "", "at the top level");
    root.allow_only({"image", "camera", "light", "object", "animation", "test"});
    Scene scene;
    scene.file = file;
    scene.image = read_image(root);
    scene.camera = read_camera(root);
    scene.lights = read_lights(root);
    scene.objects = read_scene_objects(root, file.parent_path(), shaders);
    scene.animation = read_animation(root);
    scene.test = read_test(root, scene.animation);
    return scene;
}

Scene parse_scene_file(const std::filesystem::path& file, Diagnostics& diagnostics,
                       std::span<const std::string> overrides, const ShaderCatalog& shaders) {
    const RegularFile text =
        read_input(file, "the scene file", "the scene file", diagnostics, max_scene_file_bytes);
    return parse_scene_text(text.bytes, file, diagnostics, overrides, shaders);
}

} // namespace brougham
