#include "scene/scene_overrides.hpp"

#include "scene/toml_text_guard.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <memory>
#include <string_view>
#include <vector>

#include "brougham/core/diagnostics.hpp"
#include "scene/scene_reader.hpp"

namespace brougham {

namespace {

std::vector<std::string> split_key_path(std::string_view path) {
    std::vector<std::string> segments;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = path.find('.', start);
        segments.emplace_back(path.substr(start, dot - start));
        if (dot == std::string_view::npos) break;
        start = dot + 1;
    }
    return segments;
}

std::string trimmed(std::string_view text) {
    const auto space = [](char c) { return c == ' ' || c == '\t'; };
    while (!text.empty() && space(text.front())) text.remove_prefix(1);
    while (!text.empty() && space(text.back())) text.remove_suffix(1);
    return std::string(text);
}

bool is_index(std::string_view segment) {
    return !segment.empty() && std::all_of(segment.begin(), segment.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
    });
}

bool is_bare_key(std::string_view segment) {
    return !segment.empty() && std::all_of(segment.begin(), segment.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

// An override as messages name it: a text longer than 120 bytes is cut there (a message stays
// one readable line, and every node an override creates carries this name).
std::string shortened(const std::string& text) {
    return text.size() <= 120 ? text : text.substr(0, 120) + "...";
}

// One override being applied: its text locates every message and every node it creates.
class Override {
public:
    explicit Override(const std::string& text)
        : origin_("--set " + shortened(text)) {
        const std::size_t equals = text.find('=');
        if (equals == std::string::npos || equals == 0)
            fail("expected key.path=value (e.g. camera.fov_y=30)");
        path_ = trimmed(std::string_view(text).substr(0, equals)); // "a.b = 1" reads as "a.b=1"
        if (std::count(path_.begin(), path_.end(), '.') >= max_toml_nesting)
            fail("'" + path_.substr(0, 40) + "...' has more than " +
                 std::to_string(max_toml_nesting) + " segments (brougham allows " +
                 std::to_string(max_toml_nesting) + " levels of nesting)");
        segments_ = split_key_path(path_);
        for (const std::string& segment : segments_)
            if (!is_bare_key(segment))
                fail("'" + path_ +
                     "' is not a key path (dotted keys of letters, digits, '_' and '-', "
                     "array indices from 0)");
        value_document_ = parse_located("value = " + text.substr(equals + 1));
    }

    void apply(toml::table& document) {
        toml::node* node = &document;
        std::string walked; // the path so far, for messages
        for (std::size_t i = 0; i < segments_.size(); ++i) {
            const std::string& segment = segments_[i];
            const bool last = i + 1 == segments_.size();
            if (toml::table* table = node->as_table()) {
                node = last ? assign(*table, segment)
                            : child(*table, segment, is_index(segments_[i + 1]));
            } else if (toml::array* array = node->as_array()) {
                node = last ? assign(*array, segment, walked) : child(*array, segment, walked);
            } else {
                fail(walked + " is " + toml_type_name(*node) + ", not a table or an array");
            }
            walked += (walked.empty() ? "" : ".") + segment;
        }
    }

private:
    [[noreturn]] void fail(const std::string& message) const {
        throw Error(FileLoc{origin_}, message);
    }

    // Parses a one-key document whose nodes name this override as their source.
    toml::table parse_located(const std::string& text) const {
        toml::table document;
        try {
            // The guarded order of src/scene/toml_text_guard.hpp: shadow, then the check, then the
            // text.
            if (first_excess_nesting(text))
                fail(path_ + ": the value nests more than " + std::to_string(max_toml_nesting) +
                     " levels deep");
            (void)toml::parse(ascii_shadow(text), std::string_view(origin_));
            if (first_non_ascii_outside_strings(text))
                fail(path_ + ": a non-ASCII character outside a string (quote text values: " +
                     path_ + "='\"text\"')");
            document = toml::parse(text, std::string_view(origin_));
        } catch (const toml::parse_error&) {
            fail(path_ + ": the value is not TOML (strings need quotes: " + path_ + "='\"text\"')");
        }
        if (document.size() != 1) fail(path_ + ": expected one TOML value after '='");
        return document;
    }

    toml::key located_key(const std::string& name) const {
        return toml::key(name, value_document_.source());
    }

    // A new empty table or array located at this override, for what the path creates.
    // A new empty table or array located at this override, for what the path creates. (A
    // copied node loses its source in toml++, so each is parsed; the override's name is at
    // most 126 bytes, so this stays linear in the path.)
    toml::table located_table() const {
        toml::table document = parse_located("value = {}");
        return std::move(*document.get("value")->as_table());
    }
    toml::array located_array() const {
        toml::table document = parse_located("value = []");
        return std::move(*document.get("value")->as_array());
    }

    // The node at `name`, created when missing: an array when the next segment is an index
    // (`light.0.…` in a scene without lights), else a table.
    toml::node* child(toml::table& table, const std::string& name, bool array_next) const {
        if (toml::node* existing = table.get(name)) return existing;
        if (array_next)
            return &table.insert_or_assign(located_key(name), located_array()).first->second;
        return &table.insert_or_assign(located_key(name), located_table()).first->second;
    }

    std::size_t index(const toml::array& array, const std::string& segment,
                      const std::string& walked) const {
        std::size_t i = 0;
        const auto [end, error] =
            std::from_chars(segment.data(), segment.data() + segment.size(), i);
        if (error != std::errc() || end != segment.data() + segment.size())
            fail(walked + " is an array: '" + segment + "' is not an index (0, 1, …)");
        if (i > array.size())
            fail(walked + " has " + std::to_string(array.size()) + " entries: index " + segment +
                 " is out of range (" + std::to_string(array.size()) + " appends one)");
        return i;
    }

    toml::node* child(toml::array& array, const std::string& segment,
                      const std::string& walked) const {
        const std::size_t i = index(array, segment, walked);
        if (i == array.size()) array.push_back(located_table());
        return array.get(i);
    }

    // Moves the parsed value into place; moving (not copying) keeps its source location.
    toml::node* assign(toml::table& table, const std::string& name) {
        toml::node& value = *value_document_.get("value");
        return value.visit([&](auto& typed) {
            return &table.insert_or_assign(located_key(name), std::move(typed)).first->second;
        });
    }

    toml::node* assign(toml::array& array, const std::string& segment, const std::string& walked) {
        const std::size_t i = index(array, segment, walked);
        toml::node& value = *value_document_.get("value");
        value.visit([&](auto& typed) {
            if (i == array.size())
                array.push_back(std::move(typed));
            else
                array.replace(array.cbegin() + static_cast<std::ptrdiff_t>(i), std::move(typed));
        });
        return array.get(i);
    }

    std::string origin_;
    std::string path_;
    std::vector<std::string> segments_;
    toml::table value_document_;
};

} // namespace

void apply_scene_overrides(toml::table& document, std::span<const std::string> overrides) {
    for (const std::string& text : overrides) Override(text).apply(document);
}

} // namespace brougham
