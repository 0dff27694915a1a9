// Reading a scene file (docs/scene.md) into a validated Scene.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "simulate/scene.h"

namespace wtex::sim {

// Largest scene file accepted (scenes are small hand-written JSON).
inline constexpr uint64_t kMaxSceneBytes = 4ull << 20;

// Reads and validates `path`. Every error names the file and the field, e.g.
//   "fish.json: material.specular.model: unknown model 'phongg' (expected one
//    of: none, torrance-sparrow, torrance-sparrow-full, ward)".
// Relative mesh paths are resolved against the scene file's folder.
Result<Scene> parse_scene(const std::filesystem::path& path);

// Same from already-parsed JSON; `file` is used for messages and to resolve
// relative paths.
Result<Scene> parse_scene_json(const nlohmann::json& json, const std::filesystem::path& file);

}  // namespace wtex::sim
