// Scene variants for the simulator-effects knob: the same scene with its
// `effects` object replaced (docs/scene.md), written next to the sweep's
// work files with the mesh path made absolute so it still resolves.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"

namespace wtex::bench {

// Variant names, the scene's own effects first:
//   "scene effects"           the effects as the scene lists them
//   "no effects"              every effect off
//   "shadows only"            cast shadows
//   "noise only"              sensor noise (the scene's parameters, else the defaults)
//   "scene + interreflection" the scene's effects plus one diffuse bounce
std::vector<std::string> effect_variant_names(bool quick);

// The scene JSON of one variant. InvalidArgument for an unknown name or a
// scene without an effects-capable rig (texel-grid scenes have no shadows).
Result<nlohmann::json> make_effect_variant(const nlohmann::json& scene, const std::filesystem::path& scene_path,
                                           const std::string& variant, int interreflection_samples);

// Reads and parses a scene file (clear error naming the file).
Result<nlohmann::json> read_scene(const std::filesystem::path& path);

// A file-name-safe form of a variant name ("no effects" -> "no-effects").
std::string variant_slug(const std::string& variant);

}  // namespace wtex::bench
