// Ground truth and provenance that a simulated session carries so that
// fitting and reconstruction can be scored: the true albedo (and roughness)
// maps, the specular model and parameters, and the calibration record of what
// was simulated.
#pragma once

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "common/mesh/mesh.h"
#include "common/session/session.h"
#include "common/session/session_io.h"
#include "simulate/scene.h"

namespace wtex::sim {

inline constexpr const char* kAlbedoTruthFile = "ground_truth/albedo.exr";
inline constexpr const char* kRoughnessTruthFile = "ground_truth/roughness_scale.exr";
inline constexpr const char* kKsScaleTruthFile = "ground_truth/ks_scale.exr";

// The scene's specular model and parameters as session ground truth.
SpecularTruth specular_truth(const Scene& scene);

// Writes ground_truth/albedo.exr (and roughness_scale.exr with a roughness
// map, ks_scale.exr with a ks map) and fills `truth`. The albedo is the reflectance without the light: the
// glTF texture × factor (`mesh` must then have one), else the procedural
// pattern baked at texel centres, at texel_w × texel_h when texel_w > 0 (texel
// sessions) or output.albedo_map_size² otherwise.
Status write_ground_truth_maps(const Scene& scene, const Mesh* mesh, SessionWriter& writer, GroundTruth& truth,
                               int texel_w, int texel_h);

// The calibration block every simulated session starts with: source, scene,
// seed, effects, light falloff, polarizer reference, effect parameters.
nlohmann::json base_calibration(const Scene& scene, uint64_t seed);

// A 4×4 matrix as 4 rows of 4 numbers (the session's JSON convention).
nlohmann::json pose_json(const glm::dmat4& m);

}  // namespace wtex::sim
