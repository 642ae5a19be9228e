#pragma once
// A check run on scene text before toml++ sees it.
//
// TOML 1.0 allows non-ASCII characters only inside strings and comments. toml++ 3.3 reaches
// undefined behaviour (TOML_UNREACHABLE in is_non_ascii_horizontal_whitespace) on some code
// points where it expects a token, found by fuzzing (tests/fuzz/regressions/scene/). Rejecting
// them first changes no valid scene and gives a located message instead.

#include <optional>
#include <string_view>

namespace brougham {

struct TextPosition {
    int line = 1;   // 1-based
    int column = 1; // 1-based, in characters (UTF-8 code points)
};

// Where the first non-ASCII byte outside a string or a comment is, if any.
std::optional<TextPosition> first_non_ascii_outside_strings(std::string_view text);

} // namespace brougham
