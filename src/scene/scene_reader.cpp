#include "scene/scene_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <span>

#include "brougham/core/nearest_key.hpp"

namespace brougham {

std::string toml_type_name(const toml::node& node) {
    switch (node.type()) {
    case toml::node_type::table:
        return "a table";
    case toml::node_type::array:
        return "an array";
    case toml::node_type::string:
        return "a string";
    case toml::node_type::integer:
        return "an integer";
    case toml::node_type::floating_point:
        return "a float";
    case toml::node_type::boolean:
        return "a boolean";
    case toml::node_type::date:
        return "a date";
    case toml::node_type::time:
        return "a time";
    case toml::node_type::date_time:
        return "a date-time";
    default:
        return "nothing";
    }
}

std::string format_number(double value) {
    std::array<char, 32> text{};
    const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
    return std::string(text.data(), result.ptr);
}

std::string format_number(float value) {
    std::array<char, 32> text{};
    const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
    return std::string(text.data(), result.ptr);
}

std::string format_vec3(glm::vec3 v) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
    std::string text(1, '[');
    for (int i = 0; i < 3; ++i) {
        if (i > 0) text += ", ";
        text += format_number(v[i]);
    }
    text += ']';
    return text;
}

FileLoc SceneReader::locate(const toml::source_region& region) const {
    // Override nodes name their `--set` text as their source path; they have no useful line.
    if (region.path && *region.path != file_) return FileLoc{*region.path};
    return FileLoc{file_, static_cast<int>(region.begin.line),
                   static_cast<int>(region.begin.column)};
}

void SceneReader::fail(const toml::node& at, std::string_view key, std::string_view message) const {
    throw Error(locate(at), std::string(key) + ": " + std::string(message));
}

void SceneReader::warn(const toml::node& at, std::string_view key, std::string_view message) const {
    diagnostics_.warn(locate(at), std::string(key) + ": " + std::string(message));
}

double SceneReader::number(const toml::node& node, std::string_view key) const {
    if (!node.is_number()) fail(node, key, "expected a number (got " + toml_type_name(node) + ")");
    const double value = *node.value<double>();
    if (!std::isfinite(value)) fail(node, key, "must be finite (got " + format_number(value) + ")");
    // Everything downstream is float: a double beyond its range would become inf there.
    if (std::abs(value) > std::numeric_limits<float>::max())
        fail(node, key, "is beyond the float range (got " + format_number(value) + ")");
    return value;
}

std::int64_t SceneReader::integer(const toml::node& node, std::string_view key) const {
    if (!node.is_integer())
        fail(node, key, "expected an integer (got " + toml_type_name(node) + ")");
    return node.as_integer()->get();
}

bool SceneReader::boolean(const toml::node& node, std::string_view key) const {
    if (!node.is_boolean())
        fail(node, key, "expected true or false (got " + toml_type_name(node) + ")");
    return node.as_boolean()->get();
}

std::string SceneReader::string(const toml::node& node, std::string_view key) const {
    if (!node.is_string()) fail(node, key, "expected a string (got " + toml_type_name(node) + ")");
    return node.as_string()->get();
}

namespace {

// The numbers of an array of exactly N numbers; `shape` says what was expected.
template <std::size_t N>
std::array<double, N> read_numbers(const SceneReader& reader, const toml::node& node,
                                   std::string_view key, std::string_view shape) {
    const toml::array* array = node.as_array();
    if (!array)
        reader.fail(node, key,
                    "expected " + std::string(shape) + " (got " + toml_type_name(node) + ")");
    if (array->size() != N)
        reader.fail(node, key,
                    "expected " + std::string(shape) + " (got " + std::to_string(array->size()) +
                        (array->size() == 1 ? " element)" : " elements)"));
    std::array<double, N> numbers{};
    for (std::size_t i = 0; i < N; ++i) {
        const toml::node& element = *array->get(i);
        if (!element.is_number())
            reader.fail(element, key,
                        "expected " + std::string(shape) + " (element " + std::to_string(i) +
                            " is " + toml_type_name(element) + ")");
        numbers[i] = reader.number(element, key);
    }
    return numbers;
}

} // namespace

glm::vec3 SceneReader::vec3(const toml::node& node, std::string_view key) const {
    const auto v = read_numbers<3>(*this, node, key, "an array of 3 numbers");
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

std::size_t SceneReader::choice(const toml::node& node, std::string_view key,
                                const std::vector<std::string_view>& names) const {
    std::string allowed;
    for (const std::string_view name : names)
        allowed += (allowed.empty() ? "" : ", ") + std::string(name);
    if (!node.is_string())
        fail(node, key,
             "expected a string, one of: " + allowed + " (got " + toml_type_name(node) + ")");
    const std::string_view value = node.as_string()->get();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == value) return i;
    if (const auto suggestion = nearest_key(value, names))
        fail(node, key,
             "unknown value '" + std::string(value) + "' (did you mean '" +
                 std::string(*suggestion) + "'?)");
    fail(node, key,
         "unknown value '" + std::string(value) + "' (expected one of: " + allowed + ")");
}

std::string TableReader::key(std::string_view name) const {
    return key_.empty() ? std::string(name) : key_ + "." + std::string(name);
}

void TableReader::allow_only(std::initializer_list<std::string_view> known) const {
    allow_only(std::span<const std::string_view>(known.begin(), known.size()));
}

void TableReader::allow_only(std::span<const std::string_view> names,
                             const UnknownKeyExplainer& explain) const {
    for (auto&& [name, node] : table_) {
        const std::string_view text = name.str();
        if (std::find(names.begin(), names.end(), text) != names.end()) continue;
        std::string message = "unknown key '" + std::string(text) + "' " + title_;
        const std::optional<std::string> reason = explain ? explain(text) : std::nullopt;
        if (reason) {
            message += " (" + *reason + ")";
        } else if (const auto suggestion = nearest_key(text, names)) {
            message += " (did you mean '" + std::string(*suggestion) + "'?)";
        } else {
            std::string list;
            for (const std::string_view n : names)
                list += (list.empty() ? "" : ", ") + std::string(n);
            message += " (known keys: " + list + ")";
        }
        throw Error(reader_.locate(name.source()), message);
    }
}

const toml::node& TableReader::require(std::string_view name) const {
    const toml::node* node = find(name);
    if (!node) fail("missing required key '" + std::string(name) + "'");
    return *node;
}

void TableReader::fail(std::string_view message) const {
    if (key_.empty()) throw Error(where(), std::string(message)); // the top level has no key
    reader_.fail(table_, key_, message);
}

void TableReader::fail(std::string_view name, std::string_view message) const {
    reader_.fail(require(name), key(name), message);
}

void TableReader::warn(std::string_view name, std::string_view message) const {
    reader_.warn(require(name), key(name), message);
}

std::optional<double> TableReader::number(std::string_view name) const {
    if (const toml::node* node = find(name)) return reader_.number(*node, key(name));
    return std::nullopt;
}

std::optional<std::int64_t> TableReader::integer(std::string_view name) const {
    if (const toml::node* node = find(name)) return reader_.integer(*node, key(name));
    return std::nullopt;
}

std::optional<bool> TableReader::boolean(std::string_view name) const {
    if (const toml::node* node = find(name)) return reader_.boolean(*node, key(name));
    return std::nullopt;
}

std::optional<std::string> TableReader::string(std::string_view name) const {
    if (const toml::node* node = find(name)) return reader_.string(*node, key(name));
    return std::nullopt;
}

std::optional<glm::vec3> TableReader::vec3(std::string_view name) const {
    if (const toml::node* node = find(name)) return reader_.vec3(*node, key(name));
    return std::nullopt;
}

std::optional<Quaternion> TableReader::orientation(std::string_view name) const {
    if (const toml::node* node = find(name)) return reader_.orientation(*node, key(name));
    return std::nullopt;
}

const toml::node& TableReader::component(std::string_view name, int i) const {
    return *require(name).as_array()->get(static_cast<std::size_t>(i));
}

std::optional<glm::vec3> TableReader::color(std::string_view name) const {
    const std::optional<glm::vec3> rgb = vec3(name);
    if (!rgb) return std::nullopt;
    for (int i = 0; i < 3; ++i)
        if ((*rgb)[i] < 0)
            reader_.fail(component(name, i), key(name),
                         "components must be >= 0 (got " + format_number((*rgb)[i]) + ")");
    return rgb;
}

std::optional<double> TableReader::non_negative(std::string_view name) const {
    const std::optional<double> value = number(name);
    if (value && *value < 0) fail(name, "must be >= 0 (got " + format_number(*value) + ")");
    return value;
}

namespace {

// "object.keyframe" for "object.0.keyframe": TOML headers name arrays without indices.
std::string without_indices(std::string_view key) {
    std::string dotted;
    for (std::size_t start = 0; start <= key.size();) {
        const std::size_t dot = std::min(key.find('.', start), key.size());
        const std::string_view segment = key.substr(start, dot - start);
        if (segment.find_first_not_of("0123456789") != std::string_view::npos) {
            if (!dotted.empty()) dotted += '.';
            dotted += segment;
        }
        start = dot + 1;
    }
    return dotted;
}

} // namespace

std::vector<TableReader> TableReader::tables(std::string_view name) const {
    std::vector<TableReader> tables;
    const toml::node* node = find(name);
    if (!node) return tables;
    const std::string dotted = without_indices(key(name));
    const std::string header = "[[" + dotted + "]]";
    const toml::array* array = node->as_array();
    if (!array)
        fail(name, "expected " + header + " tables (got " + toml_type_name(*node) +
                       (node->is_table() ? "; write " + header + ", not [" + dotted + "])" : ")"));
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& element = *array->get(i);
        const std::string element_key = key(name) + "." + std::to_string(i);
        if (!element.is_table())
            reader_.fail(element, element_key,
                         "expected a table (got " + toml_type_name(element) + ")");
        tables.emplace_back(reader_, *element.as_table(), element_key, "in " + header);
    }
    return tables;
}

std::optional<TableReader> TableReader::subtable(std::string_view name,
                                                 std::string_view expected) const {
    const toml::node* node = find(name);
    if (!node) return std::nullopt;
    if (!node->is_table())
        reader_.fail(*node, key(name),
                     "expected " + std::string(expected) + " (got " + toml_type_name(*node) + ")");
    // Top-level tables are named by their header, nested ones by their dotted key.
    const std::string title = key_.empty() ? "in [" + std::string(name) + "]" : "in " + key(name);
    return TableReader(reader_, *node->as_table(), key(name), title);
}

} // namespace brougham
