#pragma once
// What a shader asks of a scene's material, as plain data: the shader's name and its
// parameters (name, type, default, range). A material names its shader and gives parameter
// values in the scene, `material = { shading = "toon", bands = 4 }`; the scene parser checks
// both against a ShaderCatalog (the schemas of every shader a renderer can draw), so a typo is
// a located error before anything is drawn. The parser never sees a shader: the schema is data
// here, below the scene, and the renderer's registry (render/shader_registry.hpp) pairs each
// schema with the draws of its shader.
//
// Parameter types and what a scene writes for them:
//   number   a number (an integer is accepted), finite, within [min, max] when given
//   integer  an integer (a float is an error), within [min, max] when given
//   boolean  true or false
//   color    an array of 3 numbers, each >= 0 (linear RGB)
// A parameter the material leaves out has its default (ShaderParameters reads it so).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

namespace brougham {

// The built-in shaders' names, as scenes spell them. "blinn_phong" is an alias of
// "blinn-phong" (scenes have used both spellings).
namespace shading_names {
inline constexpr std::string_view unlit = "unlit";
inline constexpr std::string_view lambert = "lambert";
inline constexpr std::string_view blinn_phong = "blinn-phong";
inline constexpr std::string_view blinn_phong_alias = "blinn_phong";
inline constexpr std::string_view normals = "normals";
} // namespace shading_names

enum class ParameterType { number, integer, boolean, color };

// One parameter value: float for number, int for integer, bool for boolean, glm::vec3 for
// color (the variant's alternatives in ParameterType's order).
using ParameterValue = std::variant<float, int, bool, glm::vec3>;

// "a number", "an integer", "a boolean", "a colour": a type as messages name it.
std::string_view parameter_type_name(ParameterType type);

struct ShaderParameter {
    std::string name;
    ParameterType type = ParameterType::number;
    ParameterValue default_value = 0.0f;
    std::optional<double> min, max; // inclusive bounds (number and integer only)

    static ShaderParameter number(std::string name, float default_value,
                                  std::optional<double> min = {}, std::optional<double> max = {});
    static ShaderParameter integer(std::string name, int default_value, std::optional<int> min = {},
                                   std::optional<int> max = {});
    static ShaderParameter boolean(std::string name, bool default_value);
    static ShaderParameter color(std::string name, glm::vec3 default_value);
};

// A shader's parameters, in the order its documentation lists them.
struct ShaderSchema {
    std::vector<ShaderParameter> parameters;

    const ShaderParameter* find(std::string_view name) const; // null when it has none so named
};

// The keys every material has whatever its shader (docs/scene-format.md, `material`); no
// parameter may take one of these names.
inline constexpr std::string_view material_keys[] = {"shading",  "color",     "texture",
                                                     "specular", "shininess", "wrap"};

// Throws std::invalid_argument naming `shader` and the parameter when the schema is not
// usable: a name empty, repeated or one of material_keys, a default of another type than its
// parameter or outside its range, min > max, or a range on a boolean or colour.
void validate_shader_schema(std::string_view shader, const ShaderSchema& schema);

// The parameter values a material gives, by name; the scene parser has checked each against
// the shader's schema (type and range).
using ParameterValues = std::map<std::string, ParameterValue, std::less<>>;

// What a shader reads its parameters through: the material's value, else the schema's
// default. Each read throws std::invalid_argument when the schema has no parameter of that
// name and type (a mistake in the shader's code, not in a scene, which the parser checked).
class ShaderParameters {
public:
    ShaderParameters(std::string_view shader, const ShaderSchema& schema,
                     const ParameterValues& values)
        : shader_(shader)
        , schema_(&schema)
        , values_(&values) {}

    float number(std::string_view name) const;
    int integer(std::string_view name) const;
    bool boolean(std::string_view name) const;
    glm::vec3 color(std::string_view name) const;

private:
    const ParameterValue& value(std::string_view name, ParameterType type) const;

    std::string_view shader_;
    const ShaderSchema* schema_;
    const ParameterValues* values_;
};

// The shaders a scene may name, each with its schema, in the order they were added; an alias
// is a second name for one of them. What parse_scene_file checks a material against.
class ShaderCatalog {
public:
    // Throws std::invalid_argument when `name` is empty or taken, or the schema is not valid
    // (validate_shader_schema).
    void add(std::string name, ShaderSchema schema);
    // `alias` names the shader `name` names. Throws std::invalid_argument when `alias` is taken
    // or `name` unknown.
    void add_alias(std::string alias, std::string_view name);

    // The shader's own name for `name` (itself, or the one an alias stands for); empty when
    // nothing has that name.
    std::optional<std::string_view> canonical(std::string_view name) const;
    // The schema of the shader `name` (or an alias) names; null when nothing has that name.
    const ShaderSchema* schema(std::string_view name) const;
    // Every name a scene may write, aliases after the shader they stand for.
    std::vector<std::string_view> names() const;
    // The shaders (never aliases) whose schema has a parameter `parameter`.
    std::vector<std::string_view> shaders_with_parameter(std::string_view parameter) const;

private:
    struct Entry {
        std::string name;
        ShaderSchema schema;
        std::vector<std::string> aliases;
    };
    const Entry* find(std::string_view name) const;
    std::vector<Entry> entries_;
};

// The built-in shaders' catalog: unlit, lambert, blinn-phong (alias blinn_phong), normals,
// none with parameters. What a parse without a catalog of its own checks against.
ShaderCatalog builtin_shader_catalog();

} // namespace brougham
