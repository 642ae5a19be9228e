#include "scene_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>

#include "brougham/nearest_key.hpp"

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
    fail(node, key,
         "unknown value '" + std::string(value) + "' (expected one of: " + allowed + ")");
}

Quaternion SceneReader::orientation(const toml::node& node, std::string_view key) const {
    if (node.is_table()) return orientation_table(node, key);
    const toml::array* steps = node.as_array();
    if (!steps)
        fail(node, key,
             "expected { axis = [x, y, z], angle = degrees }, { quaternion = [w, x, y, z] } or "
             "an array of them (got " +
                 toml_type_name(node) + ")");
    // Each step turns what came before about the world axes (DESIGN §1).
    Quaternion total = Quaternion::identity();
    for (std::size_t i = 0; i < steps->size(); ++i) {
        const toml::node& step = *steps->get(i);
        const std::string step_key = std::string(key) + "." + std::to_string(i);
        if (!step.is_table())
            fail(step, step_key,
                 "expected { axis, angle } or { quaternion } (got " + toml_type_name(step) + ")");
        total = orientation_table(step, step_key) * total;
    }
    total.renormalize_if_needed(1e-6f);
    return total;
}

Quaternion SceneReader::orientation_table(const toml::node& node, std::string_view key) const {
    const TableReader table(*this, *node.as_table(), std::string(key), "in " + std::string(key));
    table.allow_only({"axis", "angle", "quaternion"});
    if (const toml::node* q = table.find("quaternion")) {
        if (table.has("axis") || table.has("angle"))
            table.fail("quaternion", "give either axis and angle or quaternion, not both");
        const auto v = read_numbers<4>(*this, *q, table.key("quaternion"),
                                       "an array of 4 numbers [w, x, y, z]");
        const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (length == 0) table.fail("quaternion", "must not be zero (a rotation has length 1)");
        if (std::abs(length - 1) > 1e-3)
            table.warn("quaternion", "length " + format_number(static_cast<float>(length)) +
                                         " is not 1 (off by more than 1e-3); normalized");
        // Normalize in double so the float result is as close to unit as it can be.
        return {static_cast<float>(v[0] / length), static_cast<float>(v[1] / length),
                static_cast<float>(v[2] / length), static_cast<float>(v[3] / length)};
    }
    if (!table.has("axis") && !table.has("angle"))
        table.fail("expected axis and angle (degrees), or quaternion = [w, x, y, z]");
    if (!table.has("angle")) table.fail("missing 'angle' (degrees) next to 'axis'");
    if (!table.has("axis")) table.fail("missing 'axis' next to 'angle'");
    const glm::vec3 axis = *table.vec3("axis");
    const double degrees = *table.number("angle");
    try {
        return Quaternion::from_axis_angle(axis,
                                           static_cast<float>(degrees * std::numbers::pi / 180.0));
    } catch (const std::invalid_argument&) {
        // The only way left to fail: an axis whose length is zero (or underflows to it).
        table.fail("axis", "must not be zero");
    }
}

std::string TableReader::key(std::string_view name) const {
    return key_.empty() ? std::string(name) : key_ + "." + std::string(name);
}

void TableReader::allow_only(std::initializer_list<std::string_view> known) const {
    const std::span<const std::string_view> names(known.begin(), known.size());
    for (auto&& [name, node] : table_) {
        const std::string_view text = name.str();
        if (std::find(names.begin(), names.end(), text) != names.end()) continue;
        std::string message = "unknown key '" + std::string(text) + "' " + title_;
        if (const auto suggestion = nearest_key(text, names)) {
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
