#pragma once
// Checks run on scene text before toml++ sees it.
//
// TOML 1.0 allows non-ASCII characters only inside strings and comments. toml++ 3.3 reaches
// undefined behaviour (TOML_UNREACHABLE in is_non_ascii_horizontal_whitespace) on some code
// points where it expects a token, found by fuzzing (tests/fuzz/regressions/). So a scene is
// parsed in three steps:
//   1. its ASCII shadow (every non-ASCII byte replaced by 'x') is parsed first: any syntax
//      error is reported from there, where toml++ never meets a non-ASCII character;
//   2. the shadow being well-formed, string and comment boundaries are unambiguous, and a
//      non-ASCII character outside them is rejected with its location;
//   3. only then is the real text parsed.
// No valid scene changes; malformed ones get toml++'s message at the same byte.
//
// Before any of that, two more checks, also on the raw text:
//   - a UTF-8 byte order mark at the start is skipped (strip_utf8_bom), so it neither fails
//     the ASCII check nor becomes part of the first key;
//   - nesting is bounded (first_excess_nesting): toml++ builds dotted keys and table headers
//     into nested tables without a depth limit, and a document nested some ten thousand deep
//     overflows the stack when the tree is destroyed. The scan is string- and comment-aware
//     and counts, at every key, the segments of the current table header ([[a.b]] counts one
//     more for its array), each open array or inline table, and the key's own dotted segments.

#include <optional>
#include <string>
#include <string_view>

namespace brougham {

struct TextPosition {
    int line = 1;   // 1-based
    int column = 1; // 1-based, in characters (UTF-8 code points)
};

// The text with every byte ≥ 0x80 replaced by 'x' (same length, same line structure).
std::string ascii_shadow(std::string_view text);

// Where the first non-ASCII byte outside a string or a comment is, if any. Meaningful for
// well-formed TOML (step 2 above).
std::optional<TextPosition> first_non_ascii_outside_strings(std::string_view text);

// The text without a leading UTF-8 byte order mark (EF BB BF), if it has one.
std::string_view strip_utf8_bom(std::string_view text);

// How deep a scene (or a --set value) may nest, counted as described above. The deepest
// valid scene key, `[[object.keyframe]]` then `orientation = { axis = [ ... ] }`, counts 6.
inline constexpr int max_toml_nesting = 32;

struct NestingExcess {
    TextPosition at; // the key segment or bracket that goes past the limit
    int depth = 0;
};

// Where the text first nests deeper than `limit`, if it does.
std::optional<NestingExcess> first_excess_nesting(std::string_view text,
                                                  int limit = max_toml_nesting);

} // namespace brougham
