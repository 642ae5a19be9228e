#pragma once
// Typed reading of toml++ nodes for the scene parser, with every failure located.
//
// Messages are "<where>: <key>: <what>", where <where> is `file:line:col` for a node from the
// scene file and `--set <text>` for a node an override put there (override nodes carry their
// override text as their toml source path, see scene_overrides.hpp). <key> is the node's dotted
// path, arrays indexed from 0 ("object.0.orientation.angle"), the same path `--set` takes.

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <toml++/toml.h>

#include "brougham/core/diagnostics.hpp"
#include "brougham/math/quaternion.hpp"

namespace brougham {

// "a string", "an integer", "a table"…: a node's type as messages name it.
std::string toml_type_name(const toml::node& node);

// Shortest text that reads back as `value` ("0.1", "1e+30", "nan"); the float overload gives
// "0.1" for 0.1f, where widening it to double first would give "0.10000000149011612".
std::string format_number(double value);
std::string format_number(float value);
std::string format_vec3(glm::vec3 value); // "[1, 0, 0.5]"

// Reads single nodes; each read throws brougham::Error at the node when it does not fit.
class SceneReader {
public:
    SceneReader(std::string file, Diagnostics& diagnostics)
        : file_(std::move(file))
        , diagnostics_(diagnostics) {}

    const std::string& file() const { return file_; }
    FileLoc locate(const toml::source_region& region) const;
    FileLoc locate(const toml::node& node) const { return locate(node.source()); }

    [[noreturn]] void fail(const toml::node& at, std::string_view key,
                           std::string_view message) const;
    void warn(const toml::node& at, std::string_view key, std::string_view message) const;

    // Any finite number that fits a float; integers are accepted.
    double number(const toml::node& node, std::string_view key) const;
    std::int64_t integer(const toml::node& node, std::string_view key) const;
    bool boolean(const toml::node& node, std::string_view key) const;
    std::string string(const toml::node& node, std::string_view key) const;
    // An array of exactly 3 numbers, each finite and within float range.
    glm::vec3 vec3(const toml::node& node, std::string_view key) const;
    // The index in `names` of a string value; otherwise fails with the nearest name when one is
    // close (nearest_key.hpp), else listing the allowed names.
    std::size_t choice(const toml::node& node, std::string_view key,
                       const std::vector<std::string_view>& names) const;

    // `{ axis = [x, y, z], angle = degrees }`, `{ quaternion = [w, x, y, z] }`, or an array of
    // those applied in order (total = local * total). A zero axis or quaternion fails; a
    // quaternion whose length is off 1 by more than 1e-3 warns. The result is unit length.
    Quaternion orientation(const toml::node& node,
                           std::string_view key) const; // scene_orientation.cpp

private:
    Quaternion orientation_table(const toml::node& node, std::string_view key) const;

    std::string file_;
    Diagnostics& diagnostics_;
};

// One table of the scene: its dotted key, how messages name it ("[[object]]"), its keys.
class TableReader {
public:
    TableReader(const SceneReader& reader, const toml::table& table, std::string key,
                std::string title)
        : reader_(reader)
        , table_(table)
        , key_(std::move(key))
        , title_(std::move(title)) {}

    const SceneReader& reader() const { return reader_; }
    const toml::table& table() const { return table_; }
    FileLoc where() const { return reader_.locate(table_); }
    // "camera.near" for name "near" ("near" at the top level).
    std::string key(std::string_view name) const;

    // Fails at the first key (in file order) not in `known`, suggesting the nearest known one.
    void allow_only(std::initializer_list<std::string_view> known) const;
    // The same; `explain`, when given, may say instead why an unknown key does not belong here
    // (the text in the message's parentheses; empty: the usual suggestion).
    using UnknownKeyExplainer = std::function<std::optional<std::string>(std::string_view key)>;
    void allow_only(std::span<const std::string_view> known,
                    const UnknownKeyExplainer& explain = {}) const;

    const toml::node* find(std::string_view name) const { return table_.get(name); }
    bool has(std::string_view name) const { return table_.contains(name); }
    const toml::node& require(std::string_view name) const; // fails when missing

    [[noreturn]] void fail(std::string_view message) const; // at the table itself
    [[noreturn]] void fail(std::string_view name, std::string_view message) const;
    void warn(std::string_view name, std::string_view message) const;

    // Typed reads of an optional key (empty when absent).
    std::optional<double> number(std::string_view name) const;
    std::optional<std::int64_t> integer(std::string_view name) const;
    std::optional<bool> boolean(std::string_view name) const;
    std::optional<std::string> string(std::string_view name) const;
    std::optional<glm::vec3> vec3(std::string_view name) const;
    std::optional<Quaternion> orientation(std::string_view name) const;
    // A linear RGB colour: a 3-vector with no component negative.
    std::optional<glm::vec3> color(std::string_view name) const;
    // A number >= 0 (intensities, tolerances, exponents).
    std::optional<double> non_negative(std::string_view name) const;
    // The tables of a `[[name]]` array (empty when absent).
    std::vector<TableReader> tables(std::string_view name) const;
    // Element i of the array at `name`, to point a message at one component.
    const toml::node& component(std::string_view name, int i) const;

    // An enum from its names: `choice<Cull>("cull", {{"back", Cull::back}, …})`.
    template <typename Enum>
    std::optional<Enum>
    choice(std::string_view name,
           std::initializer_list<std::pair<std::string_view, Enum>> options) const {
        const toml::node* node = find(name);
        if (!node) return std::nullopt;
        std::vector<std::string_view> names;
        for (const auto& option : options) names.push_back(option.first);
        return std::data(options)[reader_.choice(*node, key(name), names)].second;
    }

    // The sub-table at `name` (an inline table or a [a.b] table), or fails naming `expected`.
    std::optional<TableReader> subtable(std::string_view name, std::string_view expected) const;

private:
    const SceneReader& reader_;
    const toml::table& table_;
    std::string key_;
    std::string title_;
};

} // namespace brougham
