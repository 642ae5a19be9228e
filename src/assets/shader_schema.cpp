#include "brougham/assets/shader_schema.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace brougham {

std::string_view parameter_type_name(ParameterType type) {
    switch (type) {
    case ParameterType::number:
        return "a number";
    case ParameterType::integer:
        return "an integer";
    case ParameterType::boolean:
        return "a boolean";
    case ParameterType::color:
        return "a colour";
    }
    return "a number";
}

ShaderParameter ShaderParameter::number(std::string name, float default_value,
                                        std::optional<double> min, std::optional<double> max) {
    return {std::move(name), ParameterType::number, default_value, min, max};
}

ShaderParameter ShaderParameter::integer(std::string name, int default_value,
                                         std::optional<int> min, std::optional<int> max) {
    ShaderParameter p{std::move(name), ParameterType::integer, default_value, {}, {}};
    if (min) p.min = double(*min);
    if (max) p.max = double(*max);
    return p;
}

ShaderParameter ShaderParameter::boolean(std::string name, bool default_value) {
    return {std::move(name), ParameterType::boolean, default_value, {}, {}};
}

ShaderParameter ShaderParameter::color(std::string name, glm::vec3 default_value) {
    return {std::move(name), ParameterType::color, default_value, {}, {}};
}

const ShaderParameter* ShaderSchema::find(std::string_view name) const {
    for (const ShaderParameter& p : parameters)
        if (p.name == name) return &p;
    return nullptr;
}

void validate_shader_schema(std::string_view shader, const ShaderSchema& schema) {
    const auto fail = [&](const ShaderParameter& p, const std::string& what) {
        throw std::invalid_argument("shader '" + std::string(shader) + "', parameter '" + p.name +
                                    "': " + what);
    };
    for (std::size_t i = 0; i < schema.parameters.size(); ++i) {
        const ShaderParameter& p = schema.parameters[i];
        if (p.name.empty()) fail(p, "the name is empty");
        if (std::find(std::begin(material_keys), std::end(material_keys), p.name) !=
            std::end(material_keys))
            fail(p, "is a key every material has (shading, color, texture, specular, shininess, "
                    "wrap)");
        for (std::size_t j = 0; j < i; ++j)
            if (schema.parameters[j].name == p.name) fail(p, "is declared twice");
        if (p.default_value.index() != std::size_t(p.type))
            fail(p, "the default is not " + std::string(parameter_type_name(p.type)));
        const bool ranged = p.type == ParameterType::number || p.type == ParameterType::integer;
        if (!ranged && (p.min || p.max)) fail(p, "only numbers and integers have a range");
        if ((p.min && !std::isfinite(*p.min)) || (p.max && !std::isfinite(*p.max)))
            fail(p, "the range must be finite");
        if (p.min && p.max && *p.min > *p.max) fail(p, "min is above max");
        if (ranged) {
            const double d = p.type == ParameterType::number
                                 ? double(std::get<float>(p.default_value))
                                 : double(std::get<int>(p.default_value));
            if (!std::isfinite(d)) fail(p, "the default must be finite");
            if ((p.min && d < *p.min) || (p.max && d > *p.max))
                fail(p, "the default is outside the range");
        }
        if (p.type == ParameterType::color) {
            const glm::vec3 c = std::get<glm::vec3>(p.default_value);
            for (int k = 0; k < 3; ++k)
                if (!(c[k] >= 0) || !std::isfinite(c[k]))
                    fail(p, "the default colour's components must be finite and >= 0");
        }
    }
}

const ParameterValue& ShaderParameters::value(std::string_view name, ParameterType type) const {
    const ShaderParameter* p = schema_->find(name);
    if (!p || p->type != type)
        throw std::invalid_argument("shader '" + std::string(shader_) + "' has no parameter '" +
                                    std::string(name) + "' that is " +
                                    std::string(parameter_type_name(type)));
    const auto given = values_->find(name);
    if (given != values_->end() && given->second.index() == std::size_t(type)) return given->second;
    return p->default_value;
}

float ShaderParameters::number(std::string_view name) const {
    return std::get<float>(value(name, ParameterType::number));
}
int ShaderParameters::integer(std::string_view name) const {
    return std::get<int>(value(name, ParameterType::integer));
}
bool ShaderParameters::boolean(std::string_view name) const {
    return std::get<bool>(value(name, ParameterType::boolean));
}
glm::vec3 ShaderParameters::color(std::string_view name) const {
    return std::get<glm::vec3>(value(name, ParameterType::color));
}

const ShaderCatalog::Entry* ShaderCatalog::find(std::string_view name) const {
    for (const Entry& e : entries_) {
        if (e.name == name) return &e;
        for (const std::string& alias : e.aliases)
            if (alias == name) return &e;
    }
    return nullptr;
}

void ShaderCatalog::add(std::string name, ShaderSchema schema) {
    if (name.empty()) throw std::invalid_argument("a shader's name must not be empty");
    if (find(name))
        throw std::invalid_argument("a shader named '" + name + "' is already registered");
    validate_shader_schema(name, schema);
    entries_.push_back({std::move(name), std::move(schema), {}});
}

void ShaderCatalog::add_alias(std::string alias, std::string_view name) {
    if (alias.empty()) throw std::invalid_argument("a shader's name must not be empty");
    if (find(alias))
        throw std::invalid_argument("a shader named '" + alias + "' is already registered");
    for (Entry& e : entries_)
        if (e.name == name) {
            e.aliases.push_back(std::move(alias));
            return;
        }
    throw std::invalid_argument("alias '" + alias + "' names no shader ('" + std::string(name) +
                                "' is not registered)");
}

std::optional<std::string_view> ShaderCatalog::canonical(std::string_view name) const {
    if (const Entry* e = find(name)) return std::string_view(e->name);
    return std::nullopt;
}

const ShaderSchema* ShaderCatalog::schema(std::string_view name) const {
    const Entry* e = find(name);
    return e ? &e->schema : nullptr;
}

std::vector<std::string_view> ShaderCatalog::names() const {
    std::vector<std::string_view> names;
    for (const Entry& e : entries_) {
        names.push_back(e.name);
        for (const std::string& alias : e.aliases) names.push_back(alias);
    }
    return names;
}

std::vector<std::string_view>
ShaderCatalog::shaders_with_parameter(std::string_view parameter) const {
    std::vector<std::string_view> shaders;
    for (const Entry& e : entries_)
        if (e.schema.find(parameter)) shaders.push_back(e.name);
    return shaders;
}

ShaderCatalog builtin_shader_catalog() {
    ShaderCatalog catalog;
    catalog.add(std::string(shading_names::unlit), {});
    catalog.add(std::string(shading_names::lambert), {});
    catalog.add(std::string(shading_names::blinn_phong), {});
    catalog.add_alias(std::string(shading_names::blinn_phong_alias), shading_names::blinn_phong);
    catalog.add(std::string(shading_names::normals), {});
    return catalog;
}

} // namespace brougham
