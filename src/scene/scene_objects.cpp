// The `[[object]]` tables: mesh, placement, material, keyframes and spin
// (docs/scene-format.md, "[[object]]" and "Animation").

#include "scene/scene_objects.hpp"

#include <cstdint>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

namespace brougham {

namespace {

constexpr float degrees_to_radians = static_cast<float>(std::numbers::pi / 180.0);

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
            table.reader().fail(table.component(name, i), table.key(name),
                                "components must not be zero (got " + format_vec3(s) + ")");
    return s;
}

// "between 1 and 16", ">= 0", "<= 1": a parameter's range as messages state it.
std::string range_text(const ShaderParameter& p) {
    if (p.min && p.max) return "between " + format_number(*p.min) + " and " + format_number(*p.max);
    return p.min ? ">= " + format_number(*p.min) : "<= " + format_number(*p.max);
}

// One shader parameter's value, checked against its schema entry (type, then range).
ParameterValue read_parameter(const TableReader& table, const ShaderParameter& p) {
    const auto check_range = [&](double value) {
        if ((p.min && value < *p.min) || (p.max && value > *p.max))
            table.fail(p.name, "must be " + range_text(p) + " (got " + format_number(value) + ")");
    };
    switch (p.type) {
    case ParameterType::number: {
        const double value = *table.number(p.name);
        check_range(value);
        return static_cast<float>(value);
    }
    case ParameterType::integer: {
        const std::int64_t value = *table.integer(p.name);
        check_range(static_cast<double>(value));
        if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
            table.fail(p.name, "is beyond the integer range of a shader parameter (got " +
                                   std::to_string(value) + ")");
        return static_cast<int>(value);
    }
    case ParameterType::boolean:
        return *table.boolean(p.name);
    case ParameterType::color:
        return *table.color(p.name);
    }
    return 0.0f;
}

// The material: its shader first, whose schema says which parameters may follow the keys
// every material has (shader_schema.hpp).
MaterialOverride read_material(const TableReader& object, const std::filesystem::path& folder,
                               const ShaderCatalog& shaders) {
    MaterialOverride material;
    const auto table = object.subtable(
        "material", "a table { shading, color, texture, specular, shininess, wrap }");
    if (!table) return material;
    const ShaderSchema* schema = nullptr;
    if (const toml::node* node = table->find("shading")) {
        // Aliases are stored as the shader's own name: "blinn_phong" reads as "blinn-phong".
        const std::vector<std::string_view> names = shaders.names();
        const std::string_view name =
            names[table->reader().choice(*node, table->key("shading"), names)];
        material.shading = std::string(*shaders.canonical(name));
        schema = shaders.schema(name);
    }
    std::vector<std::string_view> known(std::begin(material_keys), std::end(material_keys));
    if (schema)
        for (const ShaderParameter& p : schema->parameters) known.push_back(p.name);
    // A parameter of another shader is explained rather than "did you mean"-ed.
    table->allow_only(known, [&](std::string_view key) -> std::optional<std::string> {
        const std::vector<std::string_view> owners = shaders.shaders_with_parameter(key);
        if (owners.empty()) return std::nullopt;
        std::string list;
        for (const std::string_view owner : owners)
            list += (list.empty() ? "'" : ", '") + std::string(owner) + "'";
        return "a parameter of the shader " + list + "; this material's shading is " +
               (material.shading ? "'" + *material.shading + "'"
                                 : std::string("not given (set shading to use it)"));
    });
    material.color = table->color("color");
    material.texture = scene_path(*table, "texture", folder);
    material.specular = table->color("specular");
    if (const auto shininess = table->non_negative("shininess"))
        material.shininess = static_cast<float>(*shininess);
    material.wrap =
        table->choice<WrapMode>("wrap", {{"repeat", WrapMode::repeat}, {"clamp", WrapMode::clamp}});
    if (schema)
        for (const ShaderParameter& p : schema->parameters)
            if (table->has(p.name)) material.parameters[p.name] = read_parameter(*table, p);
    return material;
}

std::vector<Keyframe> read_keyframes(const TableReader& object) {
    std::vector<Keyframe> keyframes;
    for (const TableReader& table : object.tables("keyframe")) {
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

} // namespace

std::vector<SceneObject> read_scene_objects(const TableReader& root,
                                            const std::filesystem::path& folder,
                                            const ShaderCatalog& shaders) {
    if (!root.has("object")) root.fail("missing required [[object]] (a scene draws at least one)");
    std::vector<SceneObject> objects;
    for (const TableReader& table : root.tables("object")) {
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
        object.material = read_material(table, folder, shaders);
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

} // namespace brougham
