#pragma once
// Reading a scene file (docs/scene-format.md) into a validated Scene (scene.hpp).

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "brougham/assets/shader_schema.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/scene/scene.hpp"

namespace brougham {

// The largest scene text accepted: toml++ holds a document in tens of bytes per byte of text,
// and a scene is a few kilobytes; 8 MiB bounds the parse well inside any memory budget.
inline constexpr std::size_t max_scene_file_bytes = std::size_t(8) << 20;

// Parses and validates a scene. The file is read as docs/robustness.md says for every input
// (a regular file only, recorded in the diagnostics' ledger); a UTF-8 byte order mark is
// skipped, and text nesting deeper than src/scene/toml_text_guard.hpp allows is an Error at
// the first key or bracket past the limit, before toml++ sees the text. Throws brougham::Error
// naming file:line:col and the key for anything invalid; tolerable oddities (a non-unit quaternion)
// go to `diagnostics`.
//
// `overrides` are `--set` texts, "key.path=value" with a TOML value (`camera.fov_y=30`,
// `object.0.orientation.angle=45`, `camera.projection="orthographic"`), applied in order to
// the document before validation. Messages about an overridden value are located at
// "--set <text>" instead of file:line:col.
//
// `shaders` are the shaders a material may name (`shading`) with their parameters: an unknown
// name, an unknown parameter, or a value of the wrong type or out of range is a located error
// like any other. A renderer's registry gives its catalog (ShaderRegistry::catalog(),
// render/shader_registry.hpp); the default knows the built-in shaders only. Names are stored
// as the shader's own (an alias such as "blinn_phong" becomes "blinn-phong").
Scene parse_scene_file(const std::filesystem::path& file, Diagnostics& diagnostics,
                       std::span<const std::string> overrides = {},
                       const ShaderCatalog& shaders = builtin_shader_catalog());

// The same for text in memory; `file` names it in messages and anchors relative paths.
Scene parse_scene_text(std::string_view text, const std::filesystem::path& file,
                       Diagnostics& diagnostics, std::span<const std::string> overrides = {},
                       const ShaderCatalog& shaders = builtin_shader_catalog());

} // namespace brougham
