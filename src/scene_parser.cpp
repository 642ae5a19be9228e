#include "brougham/scene.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <toml++/toml.h>

#include "scene_overrides.hpp"
#include "scene_reader.hpp"

// The scene format (DESIGN §4, docs/scene-format.md), section by section. Each reader checks
// its table's keys, reads each value through SceneReader (types, finiteness, locations) and then
// the value's own range, failing at the offending key.

namespace brougham {

namespace {

constexpr float degrees_to_radians = static_cast<float>(std::numbers::pi / 180.0);

std::string vec3_text(glm::vec3 v) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
    std::string text(1, '[');
    for (int i = 0; i < 3; ++i) {
        if (i > 0) text += ", ";
        text += format_number(v[i]);
    }
    text += ']';
    return text;
}

// The element of a 3-vector key, to point a message at the offending component.
const toml::node& component(const TableReader& table, std::string_view name, int i) {
    return *table.find(name)->as_array()->get(static_cast<std::size_t>(i));
}

// A linear RGB colour: three finite numbers, none negative.
std::optional<glm::vec3> color(const TableReader& table, std::string_view name) {
    const std::optional<glm::vec3> rgb = table.vec3(name);
    if (!rgb) return std::nullopt;
    for (int i = 0; i < 3; ++i)
        if ((*rgb)[i] < 0)
            table.reader().fail(component(table, name, i), table.key(name),
                                "components must be >= 0 (got " + format_number((*rgb)[i]) + ")");
    return rgb;
}

// A non-negative number (intensities, tolerances, exponents).
std::optional<double> non_negative(const TableReader& table, std::string_view name) {
    const std::optional<double> value = table.number(name);
    if (value && *value < 0) table.fail(name, "must be >= 0 (got " + format_number(*value) + ")");
    return value;
}

// A path relative to the scene's folder; empty strings cannot name a file.
std::optional<std::filesystem::path> scene_path(const TableReader& table, std::string_view name,
                                                const std::filesystem::path& folder) {
    const std::optional<std::string> text = table.string(name);
    if (!text) return std::nullopt;
    if (text->empty()) table.fail(name, "must not be empty (it names a file)");
    const std::filesystem::path path(*text);
    return (path.is_absolute() ? path : folder / path).lexically_normal();
}

// `scale`: one number for all axes, or [sx, sy, sz]; no component zero (it would flatten the
// object and make its normal matrix singular).
std::optional<glm::vec3> scale(const TableReader& table, std::string_view name) {
    const toml::node* node = table.find(name);
    if (!node) return std::nullopt;
    if (node->is_number()) {
        const double s = *table.number(name);
        if (static_cast<float>(s) == 0)
            table.fail(name, "must not be zero (got " + format_number(s) + ")");
        return glm::vec3(static_cast<float>(s));
    }
    if (!node->is_array())
        table.fail(name, "expected a number or an array of 3 numbers (got " +
                             toml_type_name(*node) + ")");
    const glm::vec3 s = *table.vec3(name);
    for (int i = 0; i < 3; ++i)
        if (s[i] == 0)
            table.reader().fail(component(table, name, i), table.key(name),
                                "components must not be zero (got " + vec3_text(s) + ")");
    return s;
}

// The tables of a `[[name]]` array (empty when absent).
std::vector<TableReader> array_of_tables(const TableReader& root, std::string_view name) {
    std::vector<TableReader> tables;
    const toml::node* node = root.find(name);
    if (!node) return tables;
    const std::string header = "[[" + std::string(name) + "]]";
    const toml::array* array = node->as_array();
    if (!array)
        root.fail(name,
                  "expected " + header + " tables (got " + toml_type_name(*node) +
                      (node->is_table() ? "; write " + header + ", not [" + std::string(name) + "])"
                                        : ")"));
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& element = *array->get(i);
        const std::string key = root.key(name) + "." + std::to_string(i);
        if (!element.is_table())
            root.reader().fail(element, key,
                               "expected a table (got " + toml_type_name(element) + ")");
        tables.emplace_back(root.reader(), *element.as_table(), key, "in " + header);
    }
    return tables;
}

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
    image.background = color(*table, "background").value_or(image.background);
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
            table->fail("look_at", "equals camera.position " + vec3_text(position) +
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
    for (const TableReader& table : array_of_tables(root, "light")) {
        table.allow_only({"type", "direction", "position", "color", "intensity", "shadows"});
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
        light.color = color(table, "color").value_or(light.color);
        light.intensity = static_cast<float>(non_negative(table, "intensity").value_or(1.0));
        light.shadows = table.boolean("shadows").value_or(false);
        lights.push_back(light);
    }
    return lights;
}

MaterialOverride read_material(const TableReader& object, const std::filesystem::path& folder) {
    MaterialOverride material;
    const auto table =
        object.subtable("material", "a table { shading, color, texture, specular, shininess }");
    if (!table) return material;
    table->allow_only({"shading", "color", "texture", "specular", "shininess"});
    material.shading = table->choice<Shading>("shading", {{"unlit", Shading::unlit},
                                                          {"lambert", Shading::lambert},
                                                          {"blinn_phong", Shading::blinn_phong},
                                                          {"normals", Shading::normals}});
    material.color = color(*table, "color");
    material.texture = scene_path(*table, "texture", folder);
    material.specular = color(*table, "specular");
    if (const auto shininess = non_negative(*table, "shininess"))
        material.shininess = static_cast<float>(*shininess);
    return material;
}

std::vector<Keyframe> read_keyframes(const TableReader& object) {
    std::vector<Keyframe> keyframes;
    for (const TableReader& table : array_of_tables(object, "keyframe")) {
        table.allow_only({"time", "position", "orientation", "scale"});
        Keyframe key;
        key.where = table.where();
        key.time = table.reader().number(table.require("time"), table.key("time"));
        if (key.time < 0)
            table.fail("time", "must be >= 0 seconds (got " + format_number(key.time) + ")");
        if (!keyframes.empty() && !(key.time > keyframes.back().time))
            table.fail("time", "must be later than the previous keyframe's (got " +
                                   format_number(key.time) + " after " +
                                   format_number(keyframes.back().time) + ")");
        key.position = table.vec3("position");
        key.orientation = table.orientation("orientation");
        key.scale = scale(table, "scale");
        keyframes.push_back(key);
    }
    return keyframes;
}

std::optional<Spin> read_spin(const TableReader& object) {
    const auto table = object.subtable("spin", "a table { axis, degrees_per_second }");
    if (!table) return std::nullopt;
    table->allow_only({"axis", "degrees_per_second"});
    Spin spin;
    const glm::vec3 axis = table->reader().vec3(table->require("axis"), table->key("axis"));
    if (axis == glm::vec3(0)) table->fail("axis", "must not be zero");
    spin.axis = glm::normalize(axis);
    spin.radians_per_second =
        static_cast<float>(table->reader().number(table->require("degrees_per_second"),
                                                  table->key("degrees_per_second"))) *
        degrees_to_radians;
    return spin;
}

std::vector<SceneObject> read_objects(const TableReader& root,
                                      const std::filesystem::path& folder) {
    if (!root.has("object")) root.fail("missing required [[object]] (a scene draws at least one)");
    std::vector<SceneObject> objects;
    for (const TableReader& table : array_of_tables(root, "object")) {
        table.allow_only({"mesh", "position", "orientation", "scale", "fit", "normals", "material",
                          "cull", "keyframe", "spin"});
        SceneObject object;
        object.where = table.where();
        object.mesh_where = table.reader().locate(table.require("mesh"));
        object.mesh = *scene_path(table, "mesh", folder);
        object.transform.position = table.vec3("position").value_or(glm::vec3(0));
        object.transform.orientation =
            table.orientation("orientation").value_or(Quaternion::identity());
        object.transform.scale = scale(table, "scale").value_or(glm::vec3(1));
        object.fit = table.boolean("fit").value_or(false);
        object.normals = table
                             .choice<NormalsMode>("normals", {{"auto", NormalsMode::automatic},
                                                              {"file", NormalsMode::file},
                                                              {"flat", NormalsMode::flat},
                                                              {"smooth", NormalsMode::smooth}})
                             .value_or(NormalsMode::automatic);
        object.material = read_material(table, folder);
        object.cull = table
                          .choice<CullMode>("cull", {{"back", CullMode::back},
                                                     {"front", CullMode::front},
                                                     {"none", CullMode::none}})
                          .value_or(CullMode::back);
        object.keyframes = read_keyframes(table);
        object.spin = read_spin(table);
        for (const Keyframe& key : object.keyframes)
            if (object.spin && key.orientation)
                table.fail("spin", "cannot be combined with keyframes that set orientation");
        objects.push_back(std::move(object));
    }
    if (objects.empty()) root.fail("object", "expected at least one [[object]]");
    return objects;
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
    table->allow_only({"fail", "fail_percent", "hard_fail", "warn", "frames"});
    test.fail = non_negative(*table, "fail");
    test.fail_percent = non_negative(*table, "fail_percent");
    if (test.fail_percent && *test.fail_percent > 100)
        table->fail("fail_percent",
                    "must be <= 100 (got " + format_number(*test.fail_percent) + ")");
    test.hard_fail = non_negative(*table, "hard_fail");
    test.warn = non_negative(*table, "warn");
    if (const toml::node* node = table->find("frames")) {
        const toml::array* frames = node->as_array();
        if (!frames)
            table->fail("frames",
                        "expected an array of frame numbers (got " + toml_type_name(*node) + ")");
        const int last = animation ? animation->frames - 1 : 0;
        for (const toml::node& element : *frames) {
            const std::int64_t frame = table->reader().integer(element, table->key("frames"));
            if (frame < 0 || frame > last)
                table->reader().fail(element, table->key("frames"),
                                     "frame " + std::to_string(frame) +
                                         " is outside the animation (0 to " + std::to_string(last) +
                                         ")");
            test.frames.push_back(static_cast<int>(frame));
        }
    }
    return test;
}

} // namespace

Scene parse_scene_text(std::string_view text, const std::filesystem::path& file,
                       Diagnostics& diagnostics, std::span<const std::string> overrides) {
    const std::string name = file.string();
    toml::table document;
    try {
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
    scene.objects = read_objects(root, file.parent_path());
    scene.animation = read_animation(root);
    scene.test = read_test(root, scene.animation);
    return scene;
}

Scene parse_scene_file(const std::filesystem::path& file, Diagnostics& diagnostics,
                       std::span<const std::string> overrides) {
    std::ifstream stream(file, std::ios::binary);
    if (!stream)
        throw Error(FileLoc{file.string()},
                    std::string("cannot open the scene file: ") + std::strerror(errno));
    std::ostringstream text;
    text << stream.rdbuf();
    if (stream.bad()) throw Error(FileLoc{file.string()}, "cannot read the scene file");
    return parse_scene_text(text.str(), file, diagnostics, overrides);
}

} // namespace brougham
