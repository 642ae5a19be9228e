#pragma once
// Which folders hold goldens, so that nothing but `brougham check --update` ever writes there
// (docs/design.md §5). A folder is a golden folder when it holds the marker file
// `.brougham-golden` (check --update creates it in the folder it writes goldens to; put one by
// hand in a golden folder of any name) or, as a fallback for folders made before the marker, when
// it is named `golden_images`. `render`, `compare --diff` and `check --report` refuse to write
// into a golden folder or anywhere below one.

#include <filesystem>
#include <optional>

namespace brougham {

inline constexpr const char* golden_marker_name = ".brougham-golden";

// The golden folder `output` would be written into or below, if any: the nearest folder among
// output's folder and its ancestors (links and `..` resolved) that is one, or `extra` (a
// folder treated as a golden folder for this command, e.g. check's --golden) when output lies
// in or below it.
std::optional<std::filesystem::path>
golden_folder_containing(const std::filesystem::path& output,
                         const std::filesystem::path& extra = {});

// Creates `folder`/.brougham-golden (atomically, with a line saying what it is) unless it is
// there. Throws Error when it cannot be written.
void mark_golden_folder(const std::filesystem::path& folder);

} // namespace brougham
