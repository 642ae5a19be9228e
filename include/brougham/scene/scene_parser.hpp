#pragma once
// Reading a scene file (docs/scene-format.md) into a validated Scene (scene.hpp).

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "brougham/core/diagnostics.hpp"
#include "brougham/scene/scene.hpp"

namespace brougham {

// Parses and validates a scene. Throws brougham::Error naming file:line:col and the key for
// anything invalid; tolerable oddities (a non-unit quaternion) go to `diagnostics`.
//
// `overrides` are `--set` texts, "key.path=value" with a TOML value (`camera.fov_y=30`,
// `object.0.orientation.angle=45`, `camera.projection="orthographic"`), applied in order to
// the document before validation. Messages about an overridden value are located at
// "--set <text>" instead of file:line:col.
Scene parse_scene_file(const std::filesystem::path& file, Diagnostics& diagnostics,
                       std::span<const std::string> overrides = {});

// The same for text in memory; `file` names it in messages and anchors relative paths.
Scene parse_scene_text(std::string_view text, const std::filesystem::path& file,
                       Diagnostics& diagnostics, std::span<const std::string> overrides = {});

} // namespace brougham
