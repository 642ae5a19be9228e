#pragma once
// `--set key.path=value`: edits to a parsed scene document, applied before validation so an
// override is checked exactly like the file's own value.
//
// The path is dotted keys and array indices from 0 (`camera.fov_y`, `object.0.orientation.angle`,
// `light.1.color`); the value is TOML (`30`, `[1, 0, 0]`, `"orthographic"`, `{ axis = [0, 1, 0],
// angle = 90 }`). Missing tables on the way are created; an index equal to an array's size
// appends a table. Every node an override inserts carries "--set <text>" as its toml source
// path, so messages about it are located there (see SceneReader::locate).

#include <span>
#include <string>

#include <toml++/toml.h>

namespace brougham {

// Applies `overrides` in order (a later one wins). Throws brougham::Error located at
// "--set <text>" for a malformed override or a path that runs into a non-table value.
void apply_scene_overrides(toml::table& document, std::span<const std::string> overrides);

} // namespace brougham
