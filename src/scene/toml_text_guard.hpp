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

} // namespace brougham
