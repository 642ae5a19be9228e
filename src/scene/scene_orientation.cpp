// SceneReader::orientation: the three ways a scene writes a rotation (docs/scene-format.md,
// "Orientations"), each checked where it is written.

#include "scene/scene_reader.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace brougham {

namespace {

// The numbers of `[w, x, y, z]`.
std::array<double, 4> quaternion_numbers(const SceneReader& reader, const toml::node& node,
                                         std::string_view key) {
    const toml::array* array = node.as_array();
    const std::string shape = "expected an array of 4 numbers [w, x, y, z]";
    if (!array) reader.fail(node, key, shape + " (got " + toml_type_name(node) + ")");
    if (array->size() != 4)
        reader.fail(node, key,
                    shape + " (got " + std::to_string(array->size()) +
                        (array->size() == 1 ? " element)" : " elements)"));
    std::array<double, 4> numbers{};
    for (std::size_t i = 0; i < 4; ++i) {
        const toml::node& element = *array->get(i);
        if (!element.is_number())
            reader.fail(element, key,
                        shape + " (element " + std::to_string(i) + " is " +
                            toml_type_name(element) + ")");
        numbers[i] = reader.number(element, key);
    }
    return numbers;
}

} // namespace

Quaternion SceneReader::orientation(const toml::node& node, std::string_view key) const {
    if (node.is_table()) return orientation_table(node, key);
    const toml::array* steps = node.as_array();
    if (!steps)
        fail(node, key,
             "expected { axis = [x, y, z], angle = degrees }, { quaternion = [w, x, y, z] } or "
             "an array of them (got " +
                 toml_type_name(node) + ")");
    // Each step turns what came before about the world axes (docs/design.md §4).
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
        const auto v = quaternion_numbers(*this, *q, table.key("quaternion"));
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

} // namespace brougham
