#pragma once
// "Did you mean …?": the known name nearest to a misspelt one, for messages about unknown keys
// and enum values.

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace brougham {

// Optimal-string-alignment distance: inserting, deleting or substituting a character, or
// swapping two adjacent ones, each costs 1 (so "positon" is 1 from "position" and "lenght" 1
// from "length"). Case-sensitive, byte-wise.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The name in `known` nearest to `name` when it is close enough to be a plausible typo:
// distance ≤ max(2, |name| / 3) and shorter than `name` itself (so "x" never suggests "y").
// Ties go to the earlier name in `known`. Empty when nothing is that close.
std::optional<std::string_view> nearest_key(std::string_view name,
                                            std::span<const std::string_view> known);

} // namespace brougham
